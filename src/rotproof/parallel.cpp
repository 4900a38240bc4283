/// @file
/// parallel_for on std::thread: one contiguous block per thread, the caller's thread included.
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>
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
  // One slot per block: the exception rethrown is the one of the lowest block, as a serial
  // run would have met first, whatever the timing.
  std::vector<std::exception_ptr> failures(threads);
  auto run_block = [&](std::size_t t) {
    const std::size_t begin = n * t / threads;
    const std::size_t end = n * (t + 1) / threads;
    try {
      for (std::size_t i = begin; i < end; ++i) body(i);
    } catch (...) {
      failures[t] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  std::size_t started = 1;
  try {
    for (; started < threads; ++started) workers.emplace_back(run_block, started);
  } catch (const std::system_error&) {
    // No thread to be had: the caller's thread does the remaining blocks itself.
  }
  run_block(0);
  for (std::size_t t = started; t < threads; ++t) run_block(t);
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace rotproof
