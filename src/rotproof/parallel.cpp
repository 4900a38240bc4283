/// @file
/// parallel_for on std::thread: chunks taken from a shared counter, the caller's thread included;
/// ordered_pipeline on the same threads.
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace rotproof {
namespace {

std::atomic<std::size_t> thread_cap{0};  // set_thread_cap's; 0: none

}  // namespace

std::size_t thread_budget() {
  std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
  if (const char* cap = std::getenv("ROTPROOF_THREADS")) {
    char* end = nullptr;
    const long value = std::strtol(cap, &end, 10);
    if (end != cap && *end == '\0' && value > 0) threads = std::min(threads, static_cast<std::size_t>(value));
  }
  if (const std::size_t cap = thread_cap.load(std::memory_order_relaxed); cap > 0) threads = std::min(threads, cap);
  return threads;
}

void set_thread_cap(std::size_t cap) { thread_cap.store(cap, std::memory_order_relaxed); }

namespace {

// Helper threads kept for the whole run and reused by every parallel_for: a step-15 prove
// made a dozen threads one after the other, each paying for its creation and starting with
// cold per-thread caches (printed values, cosine facts). One job at a time; a parallel_for
// called while another runs (from inside a body, or from a second thread) runs serially.
class worker_pool {
 public:
  static worker_pool& instance() {
    static worker_pool pool;
    return pool;
  }

  ~worker_pool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  // Runs job on up to `helpers` pool threads (fewer when no more can be made) and `caller` on
  // the calling thread, returning once every helper that started job has finished, and then
  // rethrowing what caller threw; false, without running anything, when another job is under way.
  bool run(std::size_t helpers, const std::function<void()>& job, const std::function<void()>& caller) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (job_ != nullptr) return false;
    try {
      while (threads_.size() < helpers) threads_.emplace_back([this] { serve(); });
    } catch (const std::system_error&) {
      helpers = threads_.size();  // no thread to be had: the others take its chunks
    }
    job_ = &job;
    ++generation_;
    seats_ = helpers;
    lock.unlock();
    wake_.notify_all();
    std::exception_ptr caller_failure;
    try {
      caller();
    } catch (...) {
      caller_failure = std::current_exception();  // the helpers still need to be waited for
    }
    lock.lock();
    seats_ = 0;  // a helper not yet awake stays out: the chunks are all taken by now
    finished_.wait(lock, [this] { return running_ == 0; });
    job_ = nullptr;
    if (caller_failure) std::rethrow_exception(caller_failure);
    return true;
  }

 private:
  worker_pool() = default;

  void serve() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && seats_ > 0); });
      if (stopping_) return;
      seen = generation_;
      --seats_;
      ++running_;
      const std::function<void()>* job = job_;
      lock.unlock();
      (*job)();
      lock.lock();
      if (--running_ == 0) finished_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;      // helpers wait here for a job
  std::condition_variable finished_;  // the caller waits here for its helpers
  std::vector<std::thread> threads_;
  const std::function<void()>* job_ = nullptr;
  std::uint64_t generation_ = 0;  // one more per job, so that a helper joins each job once
  std::size_t seats_ = 0;         // helpers the current job may still take
  std::size_t running_ = 0;       // helpers inside the current job
  bool stopping_ = false;
};

thread_local bool inside_parallel_body = false;

}  // namespace

void parallel_for(std::size_t n, std::size_t min_per_thread, const std::function<void(std::size_t)>& body) {
  parallel_for_after({}, n, min_per_thread, body);
}

void parallel_for_after(const std::function<void()>& first, std::size_t n, std::size_t min_per_thread,
                        const std::function<void(std::size_t)>& body) {
  const std::size_t threads = std::min(thread_budget(), std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_per_thread)));
  // On this thread alone: first, then every index, and first's exception (if any) after them.
  const auto serially = [&](const std::function<void()>& all) {
    std::exception_ptr first_failure;
    if (first) {
      try {
        first();
      } catch (...) {
        first_failure = std::current_exception();
      }
    }
    try {
      all();
    } catch (...) {
      if (!first_failure) throw;
    }
    if (first_failure) std::rethrow_exception(first_failure);
  };
  if (threads <= 1) {
    serially([&] {
      for (std::size_t i = 0; i < n; ++i) body(i);
    });
    return;
  }
  // Threads take chunks from a shared counter rather than one fixed block each: the work per
  // index is uneven (a singular orientation lists dozens of combinations, others two), and
  // fixed blocks would leave threads idle while one finishes. Sixteen chunks per thread keep
  // the counter cheap.
  const std::size_t chunk = std::max<std::size_t>(1, n / (threads * 16));
  std::atomic<std::size_t> next{0};
  // The exception rethrown is the one at the lowest index, as a serial run would have met
  // first, whatever the timing: a chunk stops at its first failure, and every index below the
  // lowest failing one was run (no chunk is skipped).
  std::mutex failure_guard;
  std::size_t failure_index = n;
  std::exception_ptr failure;
  auto run_chunks = [&] {
    for (std::size_t begin = next.fetch_add(chunk); begin < n; begin = next.fetch_add(chunk)) {
      const std::size_t end = std::min(n, begin + chunk);
      for (std::size_t i = begin; i < end; ++i) {
        try {
          body(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failure_guard);
          if (i < failure_index) {
            failure_index = i;
            failure = std::current_exception();
          }
          break;
        }
      }
    }
  };
  const std::function<void()> job = [&] {
    const bool outer = inside_parallel_body;
    inside_parallel_body = true;
    run_chunks();
    inside_parallel_body = outer;
  };
  // This thread runs first, then joins the helpers on job; nested or concurrent calls (the
  // pool is busy) run both on this thread alone.
  const std::function<void()> on_this_thread = [&] { serially(job); };
  if (inside_parallel_body || !worker_pool::instance().run(threads - 1, job, on_this_thread)) on_this_thread();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace rotproof

namespace rotproof {

void ordered_pipeline(std::size_t threads, std::size_t in_flight, const std::function<bool(std::size_t slot)>& produce,
                      const std::function<void(std::size_t slot)>& work,
                      const std::function<void(std::size_t slot)>& emit) {
  const auto serially = [&] {
    while (produce(0)) {
      work(0);
      emit(0);
    }
  };
  if (threads <= 1 || in_flight <= 1 || inside_parallel_body) {
    serially();
    return;
  }
  // Items are numbered in the order they are made; item k lives in slot k % in_flight. Counts
  // and flags are guarded by `guard`; a slot's contents belong to whoever the counts say: the
  // calling thread until made passes it, one worker from taking it until done, then the
  // calling thread again.
  std::mutex guard;
  std::condition_variable item_ready;     // workers wait here for an item to take, or the end
  std::condition_variable item_finished;  // the calling thread waits here for the oldest item
  std::size_t made = 0;
  std::size_t taken = 0;
  std::vector<char> done(in_flight, 0);
  std::vector<std::exception_ptr> failure(in_flight);
  bool closing = false;  // no item is taken any more

  // Works on the oldest item not yet taken; called, and returns, with the lock held.
  const auto take_one = [&](std::unique_lock<std::mutex>& lock) {
    const std::size_t slot = taken++ % in_flight;
    lock.unlock();
    std::exception_ptr failed;
    try {
      work(slot);
    } catch (...) {
      failed = std::current_exception();  // kept for the item's turn, so errors come in file order
    }
    lock.lock();
    failure[slot] = failed;
    done[slot] = 1;
    item_finished.notify_one();
  };
  const std::function<void()> worker = [&] {
    std::unique_lock<std::mutex> lock(guard);
    for (;;) {
      item_ready.wait(lock, [&] { return closing || taken < made; });
      if (closing) return;
      take_one(lock);
    }
  };
  const std::function<void()> caller = [&] {
    // However this ends, the workers must stop taking items: the pool waits for them.
    struct close_on_exit {
      std::mutex& guard;
      bool& closing;
      std::condition_variable& item_ready;
      ~close_on_exit() {
        {
          const std::lock_guard<std::mutex> lock(guard);
          closing = true;
        }
        item_ready.notify_all();
      }
    } close{guard, closing, item_ready};
    std::size_t emitted = 0;
    bool more = true;
    std::unique_lock<std::mutex> lock(guard);
    for (;;) {
      // The oldest item first, as soon as it is done: it frees a slot and keeps the output
      // flowing. Then the next item made, so that the workers never run dry, and only then a
      // share of the work.
      const std::size_t oldest = emitted % in_flight;
      if (emitted < made && done[oldest] != 0) {
        done[oldest] = 0;
        if (failure[oldest]) std::rethrow_exception(std::exchange(failure[oldest], nullptr));
        lock.unlock();
        emit(oldest);
        lock.lock();
        ++emitted;
      } else if (more && made - emitted < in_flight) {
        lock.unlock();
        more = produce(made % in_flight);
        lock.lock();
        if (more) {
          ++made;
          item_ready.notify_one();
        }
      } else if (taken < made) {
        take_one(lock);
      } else if (!more && emitted == made) {
        return;
      } else {
        // The oldest item is in a worker's hands (every item is taken): wait for it.
        item_finished.wait(lock, [&] { return done[oldest] != 0; });
      }
    }
  };
  if (!worker_pool::instance().run(threads - 1, worker, caller)) serially();
}

}  // namespace rotproof
