/// @file
/// run_ordered_in_children: forked workers sharing a job counter and a written counter (futex-waited), each reporting to the parent over a socket.
#include "ordered_children.hpp"

#include "exit_codes.hpp"
#include "failure.hpp"

#include <linux/futex.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace rotproof::cli {
namespace {

// Why processes and not threads: the jobs are GiNaC computations, and GiNaC's reference counts
// are not thread-safe; each worker has its own copy of every object. Why a few long-lived
// workers and not a process per job: a freshly forked process pays for every page it touches
// (its own, and each page of the parent's it writes to), while a later job reuses the memory
// freed by the job before. Why jobs are taken, not dealt out: cores need not be equally fast.

// Shared by the parent and every worker (an anonymous shared mapping made before the forks).
// The atomics are lock-free and address-free, so they work across processes.
struct shared_state {
  std::atomic<std::uint32_t> next_job;  // the next job to take
  std::atomic<std::uint32_t> written;   // jobs 0 .. written - 1 are written
  std::atomic<std::uint32_t> stop;      // the first failed job (n: none); nothing from it on is written
  std::atomic<std::uint32_t> changes;   // bumped after written or stop changes; the futex word
  // Followed in the mapping by n std::atomic<std::int32_t>: job i's code, stored before written
  // passes i, so that the parent knows every written job's code even if its worker died before
  // saying it.
  std::atomic<std::int32_t>* codes() { return reinterpret_cast<std::atomic<std::int32_t>*>(this + 1); }
};
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));

void announce_change(shared_state& state) {
  state.changes.fetch_add(1);
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&state.changes), FUTEX_WAKE, INT_MAX, nullptr, nullptr, 0);
}

void lower_stop(shared_state& state, std::uint32_t index) {
  std::uint32_t current = state.stop.load();
  while (index < current && !state.stop.compare_exchange_weak(current, index)) {}
  announce_change(state);
}

// Blocks until job `index` may be written (true) or never will be (false).
bool await_turn(shared_state& state, std::uint32_t index) {
  for (;;) {
    const std::uint32_t seen = state.changes.load();
    if (state.stop.load() <= index) return false;
    if (state.written.load() == index) return true;
    // Sleeps only while nothing has changed since `seen`: no wake-up is lost.
    ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&state.changes), FUTEX_WAIT, seen, nullptr, nullptr, 0);
  }
}

// What a worker tells the parent, in this order per job: taken, then written or failed.
enum class event : std::int32_t { taken, written, failed };
struct message {
  event kind;
  std::uint32_t index;
  std::int32_t code;
};

bool read_fully(int fd, void* data, std::size_t size) {
  std::size_t got = 0;
  while (got < size) {
    const ssize_t r = ::read(fd, static_cast<char*>(data) + got, size - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

void tell(int fd, event kind, std::size_t index, int code) {
  const message m{kind, static_cast<std::uint32_t>(index), static_cast<std::int32_t>(code)};
  ssize_t put = 0;
  do put = ::send(fd, &m, sizeof m, MSG_NOSIGNAL);  // a few bytes into a socket: whole or not at all
  while (put < 0 && errno == EINTR);
}

bool is_result(int code) { return code == exit_ok || code == exit_refuted; }

void work(std::size_t n, shared_state& state, int parent_fd, const std::function<job_output(std::size_t)>& job,
          const std::function<void(const std::vector<std::string>&)>& write) {
  std::deque<std::pair<std::size_t, job_output>> held;  // finished, not yet written; by index
  int failure = exit_ok;
  std::size_t failed_index = n;
  // Writes the held outputs whose turn has come; with wait, also waits for the turns.
  const auto write_held = [&](bool wait) {
    while (!held.empty()) {
      const auto index = static_cast<std::uint32_t>(held.front().first);
      if (!wait && state.written.load() != index) return;
      if (!await_turn(state, index)) std::_Exit(exit_ok);  // an earlier job failed: nothing more goes out
      try {
        write(held.front().second.pieces);
      } catch (...) {
        const int code = report_current_exception();
        lower_stop(state, index);  // before telling, as for a failed job: the others stop waiting
        tell(parent_fd, event::failed, index, code);
        std::_Exit(code);
      }
      // The code and the counter first: the parent, told, forgets the job, and could not hand
      // its turn on if this process died in between.
      state.codes()[index].store(held.front().second.code);
      state.written.store(index + 1);
      announce_change(state);
      tell(parent_fd, event::written, index, held.front().second.code);
      held.pop_front();
    }
  };
  for (;;) {
    write_held(false);
    const std::uint32_t index = state.next_job.fetch_add(1);
    if (index >= n || index >= state.stop.load()) break;
    tell(parent_fd, event::taken, index, 0);
    job_output output;
    bool moot = false;
    try {
      output = job(index);
    } catch (...) {
      // Quietly when an earlier job has failed: that failure is the one to report.
      moot = index >= state.stop.load();
      if (!moot) output.code = report_current_exception();
    }
    if (moot) break;
    if (std::fflush(nullptr) != 0 && is_result(output.code)) {
      std::fputs("rotproof: cannot flush the output streams\n", stderr);
      output.code = exit_io;
    }
    if (!is_result(output.code)) {
      failure = output.code;
      failed_index = index;
      lower_stop(state, index);  // no one starts or writes anything after it ...
      break;
    }
    held.emplace_back(index, std::move(output));
  }
  write_held(true);  // ... but what came before it is still written
  if (failure != exit_ok) {
    tell(parent_fd, event::failed, failed_index, failure);
    std::_Exit(failure);
  }
}

// A worker never returns into the code of the parent it is a copy of.
[[noreturn]] void run_worker(pid_t parent, std::size_t n, shared_state& state, int parent_fd,
                             const std::function<job_output(std::size_t)>& job,
                             const std::function<void(const std::vector<std::string>&)>& write) {
  // Ends with the parent (killed, say), rather than go on writing where no one waits for it.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) std::_Exit(exit_internal);
  try {
    work(n, state, parent_fd, job, write);
  } catch (...) {
    std::fputs("rotproof: internal error in a worker process\n", stderr);
    std::_Exit(exit_internal);
  }
  std::_Exit(exit_ok);
}

struct worker {
  pid_t pid = 0;
  int fd = -1;                      // the parent's end of the worker's socket; -1 once it has ended
  std::vector<std::size_t> taken;   // jobs it took and has not written
  bool said_failed = false;         // it reported a failed job (and then ends with its code)
};

}  // namespace

std::vector<int> run_ordered_in_children(std::size_t n, std::size_t workers,
                                         const std::function<job_output(std::size_t)>& job,
                                         const std::function<void(const std::vector<std::string>&)>& write) {
  if (n == 0) return {};
  if (n >= UINT32_MAX) throw std::logic_error("run_ordered_in_children(): too many jobs");
  workers = std::clamp<std::size_t>(workers, 1, n);

  const std::size_t mapped = sizeof(shared_state) + n * sizeof(std::atomic<std::int32_t>);
  void* mapping = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mapping == MAP_FAILED) throw std::logic_error(std::string("cannot share memory with the workers: ") + std::strerror(errno));
  auto& state = *new (mapping) shared_state{{0}, {0}, {static_cast<std::uint32_t>(n)}, {0}};
  for (std::size_t i = 0; i < n; ++i) new (state.codes() + i) std::atomic<std::int32_t>(-1);
  std::fflush(nullptr);  // or each worker would write what is still buffered once more

  // waitpid must see the workers end: a parent that ignores SIGCHLD would have them reaped unseen.
  struct sigaction child_signal {}, saved_child_signal {};
  child_signal.sa_handler = SIG_DFL;
  ::sigemptyset(&child_signal.sa_mask);
  ::sigaction(SIGCHLD, &child_signal, &saved_child_signal);

  const pid_t parent = ::getpid();
  std::vector<worker> pool(workers);
  for (std::size_t w = 0; w < workers; ++w) {
    int pair[2];
    const bool made = ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) == 0;
    const pid_t pid = made ? ::fork() : -1;
    if (pid == 0) {
      ::close(pair[0]);
      for (const worker& other : pool)
        if (other.fd >= 0) ::close(other.fd);
      run_worker(parent, n, state, pair[1], job, write);
    }
    if (pid < 0) {
      const int error = errno;
      if (made) ::close(pair[0]), ::close(pair[1]);
      if (w == 0) {
        ::sigaction(SIGCHLD, &saved_child_signal, nullptr);
        ::munmap(mapping, mapped);
        throw std::logic_error(std::string("cannot start a worker process: ") + std::strerror(error));
      }
      pool.resize(w);  // fewer workers than asked: they share out all the jobs anyway
      break;
    }
    ::close(pair[1]);
    pool[w].pid = pid;
    pool[w].fd = pair[0];
  }

  // failures[i]: the failure code reported for job i, or made up here for a job lost with its
  // worker; -1 for none.
  std::vector<int> failures(n, -1);
  // A worker has ended (its socket is closed): a job it took and did not write is where the run
  // failed; with none, a worker that ended badly may have died between taking a job and saying
  // so, and the first job not written is the one the others must not wait for.
  const auto end_of = [&](worker& w) {
    ::close(w.fd);
    w.fd = -1;
    int status = 0;
    pid_t waited = 0;
    do waited = ::waitpid(w.pid, &status, 0);
    while (waited < 0 && errno == EINTR);
    w.pid = 0;
    const bool ended_well = waited > 0 && WIFEXITED(status) && WEXITSTATUS(status) == exit_ok;
    if (w.said_failed || ended_well) {
      // It ended on its own: after the failure it reported (and stop is below what it still
      // held), or because of someone else's; either way nothing of it is lost. Lowering stop
      // again is for a worker that said it failed and died before lowering it.
      for (std::size_t i = 0; i < n; ++i)
        if (failures[i] != -1) lower_stop(state, static_cast<std::uint32_t>(i));
      return;
    }
    std::size_t lost = state.written.load();
    if (!w.taken.empty()) lost = std::max(lost, *std::min_element(w.taken.begin(), w.taken.end()));
    if (lost >= n) return;
    if (failures[lost] == -1) failures[lost] = WIFSIGNALED(status) ? 128 + WTERMSIG(status) : exit_internal;
    lower_stop(state, static_cast<std::uint32_t>(lost));  // the others must not wait for it
  };

  // Until every worker has ended: note what each reports.
  for (;;) {
    std::vector<pollfd> watched;
    std::vector<worker*> owner;
    for (worker& w : pool) {
      if (w.fd < 0) continue;
      watched.push_back({w.fd, POLLIN, 0});
      owner.push_back(&w);
    }
    if (watched.empty()) break;
    if (::poll(watched.data(), watched.size(), -1) < 0) {
      if (errno == EINTR) continue;
      // Cannot watch them: stop them rather than wait blind.
      std::fprintf(stderr, "rotproof: cannot watch the worker processes: %s\n", std::strerror(errno));
      for (worker* w : owner) ::kill(w->pid, SIGKILL);
      for (worker* w : owner) end_of(*w);
      break;
    }
    for (std::size_t k = 0; k < watched.size(); ++k) {
      if (watched[k].revents == 0) continue;
      worker& w = *owner[k];
      message m{};
      if (!read_fully(w.fd, &m, sizeof m) || m.index >= n) {
        end_of(w);
        continue;
      }
      if (m.kind == event::taken) {
        w.taken.push_back(m.index);
        continue;
      }
      w.taken.erase(std::remove(w.taken.begin(), w.taken.end(), m.index), w.taken.end());
      if (m.kind == event::failed) {
        failures[m.index] = m.code;
        w.said_failed = true;
      }
    }
  }

  // The written counter is the truth: jobs before it were written (their codes are in the
  // mapping), the one at it failed (with the first failure reported or made up), none after.
  std::vector<int> codes(n, -1);
  const std::size_t written = state.written.load();
  for (std::size_t i = 0; i < written && i < n; ++i) codes[i] = state.codes()[i].load();
  if (written < n) {
    const auto first = std::find_if(failures.begin(), failures.end(), [](int code) { return code != -1; });
    if (first != failures.end()) {
      codes[written] = *first;
    } else {
      codes[written] = exit_internal;
      std::fprintf(stderr, "rotproof: a worker process ended before job %zu of %zu was written\n", written + 1, n);
    }
  }
  ::sigaction(SIGCHLD, &saved_child_signal, nullptr);
  ::munmap(mapping, mapped);
  return codes;
}

}  // namespace rotproof::cli
