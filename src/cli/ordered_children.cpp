/// @file
/// run_ordered_in_children: forked workers that take jobs from the parent over a pipe and stream
/// each finished output back over another; the parent writes the outputs in index order.
#include "ordered_children.hpp"

#include "exit_codes.hpp"
#include "failure.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace rotproof::cli {
namespace {

// Why processes and not threads: the jobs are GiNaC computations, and GiNaC's reference counts
// are not thread-safe; each worker has its own copy of every object. Why a few long-lived
// workers and not a process per job: a freshly forked process pays for every page it touches
// (its own, and each page of the parent's it writes to), while a later job reuses the memory
// freed by the job before. Why the parent hands out jobs one at a time: cores need not be
// equally fast, so a worker gets the next job when it is free.
//
// The protocol. Parent to worker: a job index (uint32), or end of file for "no more jobs".
// Worker to parent, per job: a header {index, code, size}, then the output's bytes (its pieces
// one after another; where pieces begin does not matter to writing them). End of file from a
// worker with a job in hand means it died.

struct result_header {
  std::uint32_t index;
  std::int32_t code;
  std::uint64_t size;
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

bool write_fully(int fd, const void* data, std::size_t size) {
  std::size_t put = 0;
  while (put < size) {
    const ssize_t w = ::write(fd, static_cast<const char*>(data) + put, size - put);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    put += static_cast<std::size_t>(w);
  }
  return true;
}

// Writes every piece, gathered into as few system calls as iovec allows.
bool write_pieces_fully(int fd, const std::vector<std::string>& pieces) {
  std::vector<iovec> batch;
  const auto flush = [&] {
    for (std::size_t at = 0; at < batch.size();) {
      const ssize_t w = ::writev(fd, batch.data() + at, static_cast<int>(batch.size() - at));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return false;
      // Skip what was written: whole iovecs, then part of the next.
      auto left = static_cast<std::size_t>(w);
      while (at < batch.size() && left >= batch[at].iov_len) left -= batch[at++].iov_len;
      if (left > 0) {
        batch[at].iov_base = static_cast<char*>(batch[at].iov_base) + left;
        batch[at].iov_len -= left;
      }
    }
    batch.clear();
    return true;
  };
  for (const std::string& piece : pieces) {
    if (piece.empty()) continue;
    batch.push_back({const_cast<char*>(piece.data()), piece.size()});
    if (batch.size() == 1024 && !flush()) return false;
  }
  return flush();
}

bool is_result(int code) { return code == exit_ok || code == exit_refuted; }

// A worker: jobs in, outputs out, until its job pipe ends. Never returns into the parent's code.
[[noreturn]] void run_worker(int jobs_fd, int results_fd, const std::function<convention_part(std::size_t)>& job) {
  try {
    std::uint32_t index = 0;
    while (read_fully(jobs_fd, &index, sizeof index)) {
      convention_part output;
      try {
        output = job(index);
      } catch (...) {
        output = convention_part{{}, report_current_exception()};
      }
      if (std::fflush(nullptr) != 0 && is_result(output.code)) {
        std::fputs("rotproof: cannot flush the output streams\n", stderr);
        output.code = exit_io;
      }
      if (!is_result(output.code)) output.pieces.clear();  // a failed job's text is never written
      std::uint64_t size = 0;
      for (const std::string& piece : output.pieces) size += piece.size();
      const result_header header{index, output.code, size};
      if (!write_fully(results_fd, &header, sizeof header) || !write_pieces_fully(results_fd, output.pieces))
        std::_Exit(exit_internal);  // the parent has gone: nothing to tell anyone
    }
  } catch (...) {
    std::fputs("rotproof: internal error in a worker process\n", stderr);
    std::_Exit(exit_internal);
  }
  std::_Exit(exit_ok);
}

struct worker {
  pid_t pid = 0;
  int jobs_fd = -1;                      // the parent's end of the job pipe; -1 once closed
  int results_fd = -1;                   // the parent's end of the result pipe; -1 once it ended
  std::optional<std::size_t> in_hand;    // the job it is working on
};

// Reads a result's bytes from w; false at end of file (the worker died mid-message).
bool read_output(const worker& w, std::uint64_t size, std::string& bytes) {
  bytes.resize(static_cast<std::size_t>(size));
  return size == 0 || read_fully(w.results_fd, bytes.data(), bytes.size());
}

// The exit status of an ended worker as a job's failure code: 128 + the signal that killed it.
int reap(pid_t pid) {
  int status = 0;
  pid_t waited = 0;
  do waited = ::waitpid(pid, &status, 0);
  while (waited < 0 && errno == EINTR);
  if (waited > 0 && WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return exit_internal;
}

}  // namespace

std::vector<int> run_ordered_in_children(std::size_t n, std::size_t workers,
                                         const std::function<convention_part(std::size_t index)>& job,
                                         const std::function<void(const std::vector<std::string>& pieces)>& write) {
  if (n == 0) return {};
  if (n >= UINT32_MAX) throw std::logic_error("run_ordered_in_children(): too many jobs");
  workers = std::clamp<std::size_t>(workers, 1, n);
  std::fflush(nullptr);  // or each worker would write what is still buffered once more

  // waitpid must see the workers end: a parent that ignores SIGCHLD would have them reaped unseen.
  struct sigaction child_signal {}, saved_child_signal {};
  child_signal.sa_handler = SIG_DFL;
  ::sigemptyset(&child_signal.sa_mask);
  ::sigaction(SIGCHLD, &child_signal, &saved_child_signal);
  // A worker whose parent has gone gets EPIPE on its result pipe and ends (run_worker); the
  // parent itself writing to a pipe whose worker died must not be killed for it.
  struct sigaction ignore_pipe {}, saved_pipe {};
  ignore_pipe.sa_handler = SIG_IGN;
  ::sigemptyset(&ignore_pipe.sa_mask);

  std::vector<worker> pool;
  for (std::size_t w = 0; w < workers; ++w) {
    int jobs[2], results[2];
    if (::pipe(jobs) != 0) break;
    if (::pipe(results) != 0) {
      ::close(jobs[0]), ::close(jobs[1]);
      break;
    }
    // Room for a whole output where the kernel allows it, so that a worker rarely waits for the
    // parent to read (best effort: the default size works, only slower).
    ::fcntl(results[1], F_SETPIPE_SZ, 1 << 20);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::close(jobs[1]);
      ::close(results[0]);
      for (const worker& other : pool) {
        if (other.jobs_fd >= 0) ::close(other.jobs_fd);
        if (other.results_fd >= 0) ::close(other.results_fd);
      }
      run_worker(jobs[0], results[1], job);
    }
    ::close(jobs[0]);
    ::close(results[1]);
    if (pid < 0) {
      ::close(jobs[1]), ::close(results[0]);
      break;  // fewer workers than asked: they share out all the jobs anyway
    }
    pool.push_back(worker{pid, jobs[1], results[0], std::nullopt});
  }
  if (pool.empty()) {
    const int error = errno;
    ::sigaction(SIGCHLD, &saved_child_signal, nullptr);
    throw std::logic_error(std::string("cannot start a worker process: ") + std::strerror(error));
  }

  std::vector<int> codes(n, -1);
  std::vector<std::optional<std::vector<std::string>>> held(n);  // finished, not yet written
  std::size_t next_job = 0, written = 0;
  std::size_t stop = n;  // the first failed job: nothing from it on is started or written
  const auto fail_at = [&](std::size_t index, int code) {
    if (index < stop) {
      stop = index;
      codes[index] = code;
    }
  };
  const auto close_jobs = [](worker& w) {
    if (w.jobs_fd >= 0) ::close(w.jobs_fd);
    w.jobs_fd = -1;
  };
  // Gives w its next job, or tells it there are none.
  const auto hand_out = [&](worker& w) {
    ::sigaction(SIGPIPE, &ignore_pipe, &saved_pipe);
    const bool more = next_job < stop;
    bool sent = false;
    if (more) {
      const auto index = static_cast<std::uint32_t>(next_job);
      sent = write_fully(w.jobs_fd, &index, sizeof index);
      if (sent) w.in_hand = next_job++;
    }
    ::sigaction(SIGPIPE, &saved_pipe, nullptr);
    if (!sent) close_jobs(w);  // no more jobs, or the worker has gone (its result pipe says which)
  };
  // Writes the finished outputs whose turn has come.
  const auto write_ready = [&] {
    while (written < stop && held[written]) {
      try {
        write(*held[written]);
      } catch (...) {
        fail_at(written, report_current_exception());
        break;
      }
      held[written].reset();
      ++written;
    }
  };

  for (worker& w : pool) hand_out(w);
  for (;;) {
    std::vector<pollfd> watched;
    std::vector<worker*> owner;
    for (worker& w : pool) {
      if (w.results_fd < 0) continue;
      watched.push_back({w.results_fd, POLLIN, 0});
      owner.push_back(&w);
    }
    if (watched.empty()) break;
    if (::poll(watched.data(), watched.size(), -1) < 0) {
      if (errno == EINTR) continue;
      // Cannot watch them: stop them rather than wait blind.
      std::fprintf(stderr, "rotproof: cannot watch the worker processes: %s\n", std::strerror(errno));
      for (worker* w : owner) {
        ::kill(w->pid, SIGKILL);
        if (w->in_hand) fail_at(*w->in_hand, reap(w->pid));
        else reap(w->pid);
        close_jobs(*w);
        ::close(w->results_fd);
        w->results_fd = -1;
      }
      break;
    }
    for (std::size_t k = 0; k < watched.size(); ++k) {
      if (watched[k].revents == 0) continue;
      worker& w = *owner[k];
      result_header header{};
      const bool got_header = read_fully(w.results_fd, &header, sizeof header);
      std::optional<std::size_t> index = w.in_hand;
      std::string bytes;
      if (got_header && index && header.index == *index) {
        // The next job first, so that the worker has it as soon as it has sent this one.
        w.in_hand.reset();
        hand_out(w);
      }
      if (!got_header || !index || header.index != *index || !read_output(w, header.size, bytes)) {
        // Ended: after its last job when it had none in hand, else it died with that job (the
        // one whose output was cut short, or the one just handed out).
        close_jobs(w);
        ::close(w.results_fd);
        w.results_fd = -1;
        const int status = reap(w.pid);
        const bool cut_short = got_header && index && header.index == *index;
        if (cut_short) fail_at(*index, status);
        if (w.in_hand) fail_at(*w.in_hand, status);
        w.in_hand.reset();
        continue;
      }
      if (is_result(header.code)) {
        codes[*index] = header.code;
        held[*index] = std::vector<std::string>{std::move(bytes)};
      } else {
        fail_at(*index, header.code);
      }
      write_ready();
    }
    write_ready();
  }

  // Jobs at and after the first failure are not written: their codes say so.
  for (std::size_t i = 0; i < n; ++i) {
    if (i < written) continue;
    if (i == written && written < n) {
      if (codes[i] == -1 || is_result(codes[i])) {
        codes[i] = exit_internal;  // a job lost without a word: say so here
        std::fprintf(stderr, "rotproof: a worker process ended before job %zu of %zu was written\n", i + 1, n);
      }
      continue;
    }
    codes[i] = -1;
  }
  ::sigaction(SIGCHLD, &saved_child_signal, nullptr);
  return codes;
}

}  // namespace rotproof::cli
