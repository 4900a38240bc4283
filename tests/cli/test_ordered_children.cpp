/// @file
/// run_ordered_in_children: outputs in index order whatever the timing, codes per job, and what a failure leaves written.
#include "exit_codes.hpp"
#include "ordered_children.hpp"
#include "rotproof/io_error.hpp"

#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rotproof::cli::convention_part;
using rotproof::cli::run_ordered_in_children;

// A file the workers append to through the descriptor they inherit, read back afterwards.
struct shared_file {
  std::FILE* file = std::tmpfile();
  ~shared_file() { std::fclose(file); }
  int fd() const { return fileno(file); }
  std::string text() const {
    std::string out;
    char buffer[4096];
    for (off_t at = 0;;) {
      const ssize_t got = ::pread(fd(), buffer, sizeof buffer, at);
      if (got <= 0) return out;
      out.append(buffer, static_cast<std::size_t>(got));
      at += got;
    }
  }
};

std::string numbers(std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += std::to_string(i) + "\n";
  return out;
}

// Jobs whose length differs by index (up to 6 ms), so that later jobs often finish first.
void uneven_pause(std::size_t index) { ::usleep(static_cast<useconds_t>((index * 7919) % 7 * 1000)); }

auto writer_to(const shared_file& out) {
  return [fd = out.fd()](const std::vector<std::string>& pieces) {
    for (const std::string& piece : pieces)
      if (::write(fd, piece.data(), piece.size()) != static_cast<ssize_t>(piece.size())) throw rotproof::io_error("short write");
  };
}

}  // namespace

TEST_CASE("ordered children: every output in index order, whatever the finishing order", "[cli][workers]") {
  for (const std::size_t workers : {1, 2, 3, 5}) {
    shared_file out;
    const std::vector<int> codes = run_ordered_in_children(
        13, workers,
        [](std::size_t i) {
          uneven_pause(i);
          return convention_part{{std::to_string(i), "\n"}, i == 5 ? rotproof::cli::exit_refuted : rotproof::cli::exit_ok};
        },
        writer_to(out));
    INFO("workers " << workers);
    CHECK(out.text() == numbers(0, 13));
    std::vector<int> expected(13, 0);
    expected[5] = 1;  // a verdict, not a failure: the later jobs still run
    CHECK(codes == expected);
  }
}

TEST_CASE("ordered children: an exception stops the run after the jobs before it", "[cli][workers]") {
  shared_file out;
  const std::vector<int> codes = run_ordered_in_children(
      10, 2,
      [](std::size_t i) {
        uneven_pause(i);
        if (i == 4) throw std::runtime_error("job 4 fails on purpose");
        return convention_part{{std::to_string(i) + "\n"}, 0};
      },
      writer_to(out));
  CHECK(out.text() == numbers(0, 4));
  CHECK(codes == std::vector<int>{0, 0, 0, 0, rotproof::cli::exit_internal, -1, -1, -1, -1, -1});  // a job's own failure
}

TEST_CASE("ordered children: a worker killed by a signal is reported with it", "[cli][workers]") {
  const auto job = [](std::size_t i) {
    uneven_pause(i);
    if (i == 6) ::raise(SIGKILL);
    return convention_part{{std::to_string(i) + "\n"}, 0};
  };
  SECTION("one worker: everything before the job it died in is written") {
    shared_file out;
    const std::vector<int> codes = run_ordered_in_children(8, 1, job, writer_to(out));
    CHECK(out.text() == numbers(0, 6));
    CHECK(codes == std::vector<int>{0, 0, 0, 0, 0, 0, 128 + SIGKILL, -1});
  }
  SECTION("two workers: the dead one may have held finished jobs, which are lost with it") {
    shared_file out;
    const std::vector<int> codes = run_ordered_in_children(8, 2, job, writer_to(out));
    const auto failed = static_cast<std::size_t>(std::find(codes.begin(), codes.end(), 128 + SIGKILL) - codes.begin());
    REQUIRE(failed <= 6);
    CHECK(out.text() == numbers(0, failed));
    std::vector<int> expected(8, -1);
    std::fill(expected.begin(), expected.begin() + static_cast<std::ptrdiff_t>(failed), 0);
    expected[failed] = 128 + SIGKILL;
    CHECK(codes == expected);
  }
}

TEST_CASE("ordered children: a worker that fails still writes the jobs it finished before", "[cli][workers]") {
  // Job 0 is slow, so the other worker finishes job 1 (not yet its turn) and then fails job 2:
  // it must wait for job 0 to be written, write job 1, and only then end.
  shared_file out;
  const std::vector<int> codes = run_ordered_in_children(
      5, 2,
      [](std::size_t i) {
        if (i == 0) ::usleep(60000);
        if (i == 2) throw std::runtime_error("job 2 fails on purpose");
        return convention_part{{std::to_string(i) + "\n"}, 0};
      },
      writer_to(out));
  CHECK(out.text() == numbers(0, 2));
  CHECK(codes == std::vector<int>{0, 0, rotproof::cli::exit_internal, -1, -1});
}

TEST_CASE("ordered children: a failed write and an error code are failures too", "[cli][workers]") {
  SECTION("write throws for job 2") {
    shared_file out;
    const auto write = writer_to(out);
    const std::vector<int> codes = run_ordered_in_children(
        5, 3, [](std::size_t i) { return convention_part{{std::to_string(i) + "\n"}, 0}; },
        [&](const std::vector<std::string>& pieces) {
          if (pieces.front() == "2\n") throw rotproof::io_error("cannot write on purpose");
          write(pieces);
        });
    CHECK(out.text() == numbers(0, 2));
    CHECK(codes == std::vector<int>{0, 0, rotproof::cli::exit_io, -1, -1});
  }
  SECTION("job 0 returns the internal-error code") {
    shared_file out;
    const std::vector<int> codes = run_ordered_in_children(
        4, 2, [](std::size_t i) { return convention_part{{std::to_string(i) + "\n"}, i == 0 ? rotproof::cli::exit_internal : 0}; },
        writer_to(out));
    CHECK(out.text().empty());
    CHECK(codes == std::vector<int>{rotproof::cli::exit_internal, -1, -1, -1});
  }
}

TEST_CASE("ordered children: no jobs, and more workers than jobs", "[cli][workers]") {
  shared_file out;
  CHECK(run_ordered_in_children(0, 2, [](std::size_t) { return convention_part{}; }, writer_to(out)).empty());
  CHECK(run_ordered_in_children(2, 0, [](std::size_t i) { return convention_part{{std::to_string(i) + "\n"}, 0}; },
                                writer_to(out)) == std::vector<int>{0, 0});
  CHECK(run_ordered_in_children(1, 8, [](std::size_t i) { return convention_part{{std::to_string(i) + "\n"}, 0}; },
                                writer_to(out)) == std::vector<int>{0});
  CHECK(out.text() == "0\n1\n0\n");
}
