/// @file
/// parallel_for on std::thread: chunks taken from a shared counter, the caller's thread included.
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace rotproof {
namespace {

std::size_t thread_budget() {
  std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
  if (const char* cap = std::getenv("ROTPROOF_THREADS")) {
    char* end = nullptr;
    const long value = std::strtol(cap, &end, 10);
    if (end != cap && *end == '\0' && value > 0) threads = std::min(threads, static_cast<std::size_t>(value));
  }
  return threads;
}

}  // namespace

void parallel_for(std::size_t n, std::size_t min_per_thread, const std::function<void(std::size_t)>& body) {
  const std::size_t threads = std::min(thread_budget(), std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_per_thread)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  // Threads take chunks from a shared counter rather than one fixed block each: the work per
  // index is uneven (a singular orientation lists dozens of combinations, others two), and
  // with fixed halves the main thread took 78 % of the samples of `table --step 15` (perf).
  // Sixteen chunks per thread keep the counter cheap.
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
  std::vector<std::thread> workers;
  try {
    for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(run_chunks);
  } catch (const std::system_error&) {
    // No thread to be had: the caller's thread takes the chunks the others would have.
  }
  run_chunks();
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace rotproof
