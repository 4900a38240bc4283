/// @file
/// parallel_for, parallel_for_after and ordered_pipeline: every index (item) exactly once, the
/// same results on one thread as on all, order and bounds kept, and exceptions carried back to
/// the caller.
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

// With two threads allowed, a parallel_for of slow indices (so that the caller cannot take them
// all before its helper wakes) runs on two threads: the pool is not left busy by what came
// before.
void check_pool_has_its_helper() {
  if (std::thread::hardware_concurrency() < 2) return;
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
  // Nor do those failures leave the pool busy: the next call still has its helper.
  check_pool_has_its_helper();
}

namespace {

// One slot of a pipeline under test: which item it holds and how far that item has got.
struct pipeline_slot {
  enum class stage { empty, made, worked } at = stage::empty;
  std::size_t item = 0;
  std::size_t result = 0;
};

// Uneven work: every seventh item takes longer, so that later items finish before earlier ones.
void uneven_pause(std::size_t item) {
  if (item % 7 == 3) std::this_thread::sleep_for(std::chrono::microseconds(300));
}

}  // namespace

TEST_CASE("ordered_pipeline: every item worked on once, emitted in order on the calling thread, within its bound", "[parallel]") {
  const std::thread::id caller = std::this_thread::get_id();
  for (const std::size_t threads : {1UL, 2UL, 4UL}) {
    for (const std::size_t in_flight : {1UL, 3UL, 8UL}) {
      INFO("threads " << threads << ", in flight " << in_flight);
      const std::size_t n = 400;
      std::vector<pipeline_slot> slots(in_flight);
      std::vector<std::atomic<int>> worked(n);
      std::size_t made = 0;
      std::size_t emitted = 0;
      bool slots_respected = true;  // a slot made again before its emit, or emitted unworked
      bool bound_kept = true;
      bool on_caller = true;
      std::vector<std::size_t> order;
      ordered_pipeline(
          threads, in_flight,
          [&](std::size_t slot) {
            if (made == n) return false;
            on_caller = on_caller && std::this_thread::get_id() == caller;
            slots_respected = slots_respected && slots[slot].at == pipeline_slot::stage::empty;
            bound_kept = bound_kept && made - emitted < in_flight;
            slots[slot] = {pipeline_slot::stage::made, made++, 0};
            return true;
          },
          [&](std::size_t slot) {
            pipeline_slot& s = slots[slot];
            uneven_pause(s.item);
            worked[s.item].fetch_add(1);
            s.result = s.item * s.item;
            s.at = pipeline_slot::stage::worked;
          },
          [&](std::size_t slot) {
            on_caller = on_caller && std::this_thread::get_id() == caller;
            slots_respected = slots_respected && slots[slot].at == pipeline_slot::stage::worked &&
                              slots[slot].result == slots[slot].item * slots[slot].item;
            order.push_back(slots[slot].item);
            slots[slot].at = pipeline_slot::stage::empty;
            ++emitted;
          });
      CHECK(slots_respected);
      CHECK(bound_kept);
      CHECK(on_caller);
      REQUIRE(order.size() == n);
      for (std::size_t i = 0; i < n; ++i) REQUIRE(order[i] == i);
      for (const auto& w : worked) REQUIRE(w.load() == 1);
    }
  }
}

TEST_CASE("ordered_pipeline: the work is shared with the pool's threads", "[parallel]") {
  if (std::thread::hardware_concurrency() < 2) return;
  std::mutex guard;
  std::set<std::thread::id> threads;
  std::size_t made = 0;
  ordered_pipeline(
      2, 4, [&](std::size_t) { return made++ < 200; },
      [&](std::size_t) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        const std::lock_guard<std::mutex> lock(guard);
        threads.insert(std::this_thread::get_id());
      },
      [](std::size_t) {});
  CHECK(threads.size() == 2);
}

TEST_CASE("ordered_pipeline: a failed item's exception comes at its turn, after the items before it", "[parallel]") {
  for (const std::size_t threads : {1UL, 4UL}) {
    INFO("threads " << threads);
    std::vector<std::size_t> item_in(8);
    std::size_t made = 0;
    std::atomic<int> running{0};
    std::vector<std::size_t> order;
    // Item 10 fails late, item 30 at once: a pipeline passing on the first failure to finish
    // would report item 30's.
    REQUIRE_THROWS_WITH(ordered_pipeline(
                            threads, item_in.size(),
                            [&](std::size_t slot) {
                              item_in[slot] = made++;
                              return made <= 100;
                            },
                            [&](std::size_t slot) {
                              running.fetch_add(1);
                              const std::size_t item = item_in[slot];
                              if (item == 10) std::this_thread::sleep_for(std::chrono::milliseconds(5));
                              running.fetch_sub(1);
                              if (item == 10) throw std::runtime_error("item 10");
                              if (item == 30) throw std::runtime_error("item 30");
                            },
                            [&](std::size_t slot) { order.push_back(item_in[slot]); }),
                        "item 10");
    CHECK(running.load() == 0);  // no work left running behind the caller's back
    CHECK(made <= 10 + item_in.size() + 1);
    REQUIRE(order.size() == 10);
    for (std::size_t i = 0; i < order.size(); ++i) CHECK(order[i] == i);
  }
}

TEST_CASE("ordered_pipeline: an exception from emit or produce comes at once, once the work under way is done", "[parallel]") {
  for (const bool from_emit : {true, false}) {
    INFO((from_emit ? "emit" : "produce"));
    std::vector<std::size_t> item_in(8);
    std::size_t made = 0;
    std::atomic<int> running{0};
    std::size_t emitted = 0;
    REQUIRE_THROWS_WITH(ordered_pipeline(
                            4, item_in.size(),
                            [&](std::size_t slot) {
                              if (!from_emit && made == 20) throw std::runtime_error("stop");
                              item_in[slot] = made++;
                              return true;  // endless: only the exception ends it
                            },
                            [&](std::size_t) {
                              running.fetch_add(1);
                              std::this_thread::sleep_for(std::chrono::microseconds(500));
                              running.fetch_sub(1);
                            },
                            [&](std::size_t slot) {
                              if (from_emit && item_in[slot] == 5) throw std::runtime_error("stop");
                              ++emitted;
                            }),
                        "stop");
    CHECK(running.load() == 0);
    if (from_emit) CHECK(emitted == 5);
    else CHECK(made == 20);
  }
  // Nor is the pool left busy: the next parallel_for still has its helper.
  check_pool_has_its_helper();
}

TEST_CASE("ordered_pipeline: inside a parallel_for body, all on that body's thread", "[parallel]") {
  const thread_cap cap("4");
  std::atomic<bool> elsewhere{false};
  std::vector<std::atomic<int>> emitted(8);
  parallel_for(8, 1, [&](std::size_t i) {
    const std::thread::id here = std::this_thread::get_id();
    int made = 0;
    ordered_pipeline(
        4, 8, [&](std::size_t) { return made++ < 50; },
        [&](std::size_t) {
          if (std::this_thread::get_id() != here) elsewhere = true;
        },
        [&](std::size_t) { emitted[i].fetch_add(1); });
  });
  CHECK_FALSE(elsewhere.load());
  for (const auto& e : emitted) CHECK(e.load() == 50);
}
