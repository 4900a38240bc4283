/// @file
/// parallel_for and parallel_for_after: every index exactly once, the same results on one thread
/// as on all, and exceptions carried back to the caller.
#include "rotproof/exact.hpp"
#include "rotproof/parallel.hpp"
#include "rotproof/polynomial_matrix.hpp"
#include "rotproof/convention.hpp"
#include "rotproof/symbolic.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace rotproof;

namespace {

// Sets ROTPROOF_THREADS for one scope.
struct thread_cap {
  explicit thread_cap(const char* value) { ::setenv("ROTPROOF_THREADS", value, 1); }
  ~thread_cap() { ::unsetenv("ROTPROOF_THREADS"); }
};

std::vector<exact_matrix> grid_with(const char* threads) {
  const thread_cap cap(threads);
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  return polynomial_matrix(rotation_matrix(conv, sym), sym).on_grid(30);
}

}  // namespace

TEST_CASE("parallel_for: every index exactly once, also when the work is split", "[parallel]") {
  for (const std::size_t n : {0UL, 1UL, 7UL, 1000UL, 4097UL}) {
    std::vector<std::atomic<int>> visits(n);
    parallel_for(n, 1, [&](std::size_t i) { visits[i].fetch_add(1); });
    for (std::size_t i = 0; i < n; ++i) REQUIRE(visits[i].load() == 1);
  }
}

TEST_CASE("parallel_for: one thread and all threads give the same exact grid", "[parallel]") {
  const std::vector<exact_matrix> one = grid_with("1");
  const std::vector<exact_matrix> all = grid_with("64");
  REQUIRE(one.size() == 1728);
  REQUIRE(one == all);
  // And the comparison can fail: a changed entry is seen.
  std::vector<exact_matrix> changed = all;
  changed[1000][1][2] = changed[1000][1][2] + exact(1);
  REQUIRE_FALSE(one == changed);
}

TEST_CASE("parallel_for: an exception reaches the caller, the one a serial run meets first", "[parallel]") {
  REQUIRE_THROWS_AS(parallel_for(1000, 1,
                                 [](std::size_t i) {
                                   if (i == 777) throw std::domain_error("index 777");
                                 }),
                    std::domain_error);
  // Two failures in different blocks: the lower index wins on every run and thread count.
  auto two_failures = [](std::size_t i) {
    if (i == 900) throw std::runtime_error("late");
    if (i == 100) throw std::runtime_error("early");
  };
  for (int run = 0; run < 20; ++run) REQUIRE_THROWS_WITH(parallel_for(1000, 1, two_failures), "early");
  const thread_cap one("1");
  REQUIRE_THROWS_WITH(parallel_for(1000, 1, two_failures), "early");
}

TEST_CASE("parallel_for: a parallel_for inside a body runs every inner index exactly once", "[parallel]") {
  const thread_cap cap("4");
  std::vector<std::atomic<int>> visits(50 * 40);
  parallel_for(50, 1, [&](std::size_t i) {
    parallel_for(40, 1, [&](std::size_t j) { visits[i * 40 + j].fetch_add(1); });
  });
  for (const auto& v : visits) REQUIRE(v.load() == 1);
}

namespace {
std::atomic<int> threads_seen{0};
thread_local bool counted = false;
}  // namespace

TEST_CASE("parallel_for: helper threads are kept and reused from call to call", "[parallel]") {
  // A thread counts itself the first time it runs a body; threads made per call would count
  // again on every call.
  const thread_cap cap("4");
  for (int call = 0; call < 30; ++call) {
    parallel_for(4000, 1, [](std::size_t) {
      if (!counted) {
        counted = true;
        threads_seen.fetch_add(1);
      }
    });
  }
  CHECK(threads_seen.load() >= 1);
  CHECK(threads_seen.load() <= 4);
}

TEST_CASE("parallel_for_after: first once on the calling thread, every index once, on any thread count", "[parallel]") {
  for (const char* threads : {"1", "4"}) {
    const thread_cap cap(threads);
    INFO("ROTPROOF_THREADS=" << threads);
    const std::thread::id caller = std::this_thread::get_id();
    int firsts = 0;
    bool first_on_caller = false;
    std::vector<std::atomic<int>> visits(3000);
    parallel_for_after(
        [&] {
          ++firsts;
          first_on_caller = std::this_thread::get_id() == caller;
        },
        visits.size(), 1, [&](std::size_t i) { visits[i].fetch_add(1); });
    REQUIRE(firsts == 1);
    REQUIRE(first_on_caller);
    for (const auto& v : visits) REQUIRE(v.load() == 1);
  }
}

TEST_CASE("parallel_for_after: first's exception comes back once every index has run", "[parallel]") {
  for (const char* threads : {"1", "4"}) {
    const thread_cap cap(threads);
    INFO("ROTPROOF_THREADS=" << threads);
    std::vector<std::atomic<int>> visits(3000);
    const auto count = [&](std::size_t i) { visits[i].fetch_add(1); };
    REQUIRE_THROWS_WITH(parallel_for_after([] { throw std::runtime_error("first failed"); }, visits.size(), 1, count),
                        "first failed");
    for (const auto& v : visits) REQUIRE(v.load() == 1);
    // first's failure wins over the body's, and without one the body's comes back.
    const auto fail_at_5 = [](std::size_t i) {
      if (i == 5) throw std::runtime_error("body failed");
    };
    REQUIRE_THROWS_WITH(parallel_for_after([] { throw std::runtime_error("first failed"); }, 100, 1, fail_at_5),
                        "first failed");
    REQUIRE_THROWS_WITH(parallel_for_after([] {}, 100, 1, fail_at_5), "body failed");
  }
  // Nor do those failures leave the pool busy: the next call still has its helper (slow
  // indices, so that the caller cannot take them all before it wakes).
  if (std::thread::hardware_concurrency() >= 2) {
    const thread_cap cap("2");
    std::mutex guard;
    std::set<std::thread::id> threads;
    parallel_for(200, 1, [&](std::size_t) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      const std::lock_guard<std::mutex> lock(guard);
      threads.insert(std::this_thread::get_id());
    });
    CHECK(threads.size() == 2);
  }
}
