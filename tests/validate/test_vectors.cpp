/// @file
/// Test vectors: reproducible from the seed, the grid first, and validate accepts them.
#include "validate/validation.hpp"
#include "validate/vectors.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace rotproof;
using namespace rotproof::validate;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

validation_summary validate_text(const std::string& text, const convention& conv) {
  char name[] = "/tmp/rotproof-vectors-XXXXXX";
  const int fd = ::mkstemp(name);
  REQUIRE(fd >= 0);
  ::close(fd);
  std::ofstream(name) << text;
  validation_request request;
  request.path = name;
  request.options.conv = conv;
  long failures = 0;
  const validation_summary s = run_validation(request, {}, [&](const row_outcome& o) { failures += o.failed(); });
  std::remove(name);
  CHECK(failures == s.failed);
  return s;
}
}  // namespace

TEST_CASE("vectors: header, grid rows, 17 significant digits") {
  vectors_request request;
  request.conv = heading_attitude_bank();
  const std::vector<std::string> lines = lines_of(make_vectors(request));
  REQUIRE(lines.size() == 65);
  CHECK(lines[0] == "heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22,qw,qx,qy,qz");
  CHECK(lines[1] == "0,0,0,1,0,0,0,1,0,0,0,1,1,0,0,0");
  CHECK(lines[2] == "0,0,90,1,0,0,0,0,-1,0,1,0,0.70710678118654757,0.70710678118654757,0,0");
}

TEST_CASE("vectors: random angles depend on the seed only, in the canonical ranges") {
  CHECK(random_angles(7, 3, false) == random_angles(7, 3, false));
  CHECK(random_angles(7, 3, false) != random_angles(8, 3, false));
  for (long i = 0; i < 1000; ++i) {
    const std::array<double, 3> a = random_angles(1, i, false);
    CHECK((a[0] >= -180 && a[0] < 180 && a[1] >= -90 && a[1] <= 90 && a[2] >= -180 && a[2] < 180));
  }
  vectors_request request;
  request.conv = heading_attitude_bank();
  request.random = 5;
  request.seed = 42;
  CHECK(make_vectors(request) == make_vectors(request));
}

TEST_CASE("vectors of every convention, CSV and JSON Lines, validate clean") {
  for (bool passive : {false, true}) {
    for (convention conv : all_conventions()) {
      conv.passive = passive;
      vectors_request request;
      request.conv = conv;
      request.step = 90;
      request.random = 20;
      for (bool jsonl : {false, true}) {
        request.jsonl = jsonl;
        const validation_summary s = validate_text(make_vectors(request), conv);
        INFO(conv.full_id() << (jsonl ? " jsonl" : " csv"));
        CHECK(s.rows == 84);
        CHECK(s.failed == 0);
        CHECK(s.max_error < 1e-15);
      }
    }
  }
}

TEST_CASE("vectors in JSON Lines carry the exact values of grid rows") {
  vectors_request request;
  request.conv = heading_attitude_bank();
  request.step = 45;
  request.jsonl = true;
  const std::vector<std::string> lines = lines_of(make_vectors(request));
  REQUIRE(lines.size() == 512);
  CHECK(lines[1].find("\"m11\": 0.70710678118654757") != std::string::npos);
  CHECK(lines[1].find("\"m11\": \"sqrt(2)/2\"") != std::string::npos);
}
