// The Maxima re-check: its claim list matches what prove certifies, `prove --emit maxima` writes
// it, Maxima passes every claim of the genuine script, and fails exactly the corrupted claims.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include "maxima_input.hpp"
#include "report/maxima_script.hpp"
#include "rotproof/table_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace rotproof;

namespace {

const proof_input& genuine() {
  static const proof_input in = make_proof_input(heading_attitude_bank());
  return in;
}

std::size_t count_prefix(const std::vector<std::string>& names, const std::string& prefix) {
  return static_cast<std::size_t>(std::count_if(names.begin(), names.end(), [&](const std::string& n) {
    return n.compare(0, prefix.size(), prefix) == 0;
  }));
}

// A fresh scratch folder per test case, removed at the end.
struct scratch_dir {
  std::filesystem::path path;
  explicit scratch_dir(const std::string& tag) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("rotproof-maxima-" + tag + "-XXXXXX")).string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~scratch_dir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  scratch_dir(const scratch_dir&) = delete;
  scratch_dir& operator=(const scratch_dir&) = delete;
};

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, returns its standard output and error together; status gets its
// exit status (-1 when it did not exit normally).
std::string run(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int raw = pclose(pipe);
  if (status != nullptr) *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

struct maxima_result {
  std::vector<std::string> passed, failed, order;  // order: every claim line's name, as printed
  std::string summary;                             // the "rotproof-maxima: ..." line
  std::string output;                              // everything, for failure messages
};

// Runs Maxima on a script file the way the README says, and sorts its claim lines.
maxima_result run_maxima(const std::filesystem::path& script) {
  maxima_result r;
  r.output = run(std::string(ROTPROOF_MAXIMA) + " -q -r 'batchload(\"" + script.string() + "\")$' </dev/null");
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("PASS ", 0) == 0) {
      r.passed.push_back(line.substr(5));
      r.order.push_back(line.substr(5));
    } else if (line.rfind("FAIL ", 0) == 0) {
      r.failed.push_back(line.substr(5));
      r.order.push_back(line.substr(5));
    } else if (line.rfind("rotproof-maxima: ", 0) == 0) {
      r.summary = line;
    }
  }
  return r;
}

std::string summary_line(std::size_t claims, std::size_t failed) {
  return "rotproof-maxima: " + std::to_string(claims) + " claims, " + std::to_string(claims - failed) + " passed, " +
         std::to_string(failed) + " failed";
}

}  // namespace

TEST_CASE("maxima: the claims are those prove certifies, uniquely named", "[maxima]") {
  const proof_input& in = genuine();
  const std::vector<std::string> names = maxima_claim_names(make_maxima_input(in));
  const std::set<std::string> unique(names.begin(), names.end());
  CHECK(unique.size() == names.size());
  for (const std::string& n : names) {
    INFO(n);
    CHECK(n.find_first_of(" \t\n\"") == std::string::npos);
  }
  // Every theorem prove runs is restated, and each claim belongs to one of them.
  std::map<std::string, certificate> certified;
  for (const theorem& t : all_theorems()) certified.emplace(t.name, t.prove(in));
  for (const auto& [name, cert] : certified) {
    INFO(name);
    CHECK(cert.outcome == verdict::proven);
    CHECK((count_prefix(names, name + "/") > 0 || std::count(names.begin(), names.end(), name) == 1));
  }
  for (const std::string& n : names) {
    INFO(n);
    CHECK(certified.count(n.substr(0, n.find('/'))) == 1);
  }
  // One claim per grid step and per orientation, as many as the certificates list.
  const std::size_t orientations = in.table.orientations.size();
  CHECK(orientations == 24);
  CHECK(count_prefix(names, "grid/") == certified.at("grid").steps.size() + 1);  // + the table's combinations
  CHECK(count_prefix(names, "encodings/") == 3 * certified.at("encodings").steps.size());
  CHECK(count_prefix(names, "singularities/") == 2 + orientations);
  CHECK(count_prefix(names, "grid/") == 64 + 1);
  CHECK(count_prefix(names, "twenty-four/") == 3);
  CHECK(count_prefix(names, "gimbal-lock/") == 2);
  CHECK(count_prefix(names, "group/") == 2);
  CHECK(names.size() == 3 + 65 + 3 + 2 + orientations + 2 + 3 * orientations + 2);
  CHECK(names.front() == "closed-form");
  CHECK(names.back() == "group/classes");
}

TEST_CASE("maxima: one theorem's script restates only that theorem", "[maxima]") {
  CHECK(maxima_claim_names(make_maxima_input(genuine(), {"gimbal-lock"})) ==
        std::vector<std::string>{"gimbal-lock/+90", "gimbal-lock/-90"});
  CHECK(maxima_claim_names(make_maxima_input(genuine(), {"grid"})).size() == 65);
}

TEST_CASE("maxima: the script is the same from run to run and from input to input", "[maxima]") {
  // GiNaC's term order follows memory addresses: a second input built anew must print alike.
  const std::string a = maxima_script(make_maxima_input(genuine()));
  const std::string b = maxima_script(make_maxima_input(make_proof_input(heading_attitude_bank())));
  CHECK(a == b);
  CHECK(a.find("rp_c1*rp_c2") != std::string::npos);
  CHECK(a.find("[sqrt(2)/2, 0, -sqrt(2)/2, 0]") != std::string::npos);
}

TEST_CASE("maxima: a table of another step than the grid's is refused", "[maxima]") {
  maxima_input in = make_maxima_input(genuine());
  in.table.step = 45;
  CHECK_THROWS_AS(maxima_claim_names(in), std::invalid_argument);
  in = make_maxima_input(genuine());
  in.step = 7;
  CHECK_THROWS_AS(maxima_script(in), std::invalid_argument);
}

TEST_CASE("maxima: prove --emit is documented, excludes --format, and follows NAME", "[maxima][cli]") {
  const std::string cli = ROTPROOF_CLI;
  int status = 0;
  const std::string help = run(cli + " prove --help", &status);
  CHECK(status == 0);
  CHECK_THAT(help, Catch::Contains("--emit") && Catch::Contains("batchload"));
  run(cli + " prove --emit maxima --format json", &status);
  CHECK(status == 2);  // --emit replaces the output format
  run(cli + " prove --emit sympy", &status);
  CHECK(status == 2);
  const std::string one = run(cli + " prove gimbal-lock --emit maxima", &status);
  CHECK(status == 0);
  CHECK(one == maxima_script(make_maxima_input(genuine(), {"gimbal-lock"})));
}

TEST_CASE("maxima: Maxima passes every claim of the script prove --emit maxima writes", "[maxima][slow]") {
  scratch_dir dir("good");
  const std::filesystem::path script = dir.path / "recheck.mac";
  const std::string cli = run(std::string(ROTPROOF_CLI) + " prove --emit maxima -o " + script.string());
  INFO(cli);
  const maxima_input input = make_maxima_input(genuine());
  REQUIRE(read_file(script) == maxima_script(input));

  const maxima_result r = run_maxima(script);
  INFO("maxima output:\n" << r.output);
  const std::vector<std::string> expected = maxima_claim_names(input);
  CHECK(r.failed.empty());
  CHECK(r.order == expected);  // none missing, none extra, in order
  CHECK(r.passed.size() == expected.size());
  CHECK(r.summary == summary_line(expected.size(), 0));
}

TEST_CASE("maxima: Maxima fails exactly the claims of a deliberately wrong table", "[maxima][slow]") {
  maxima_input input = make_maxima_input(genuine());
  std::vector<orientation>& o = input.table.orientations;
  REQUIRE(o.size() == 24);
  // Orientation 5: the quaternion's z sign flipped (still a canonical-looking unit quaternion).
  REQUIRE(!o[4].q.z.is_zero());
  o[4].q.z = -o[4].q.z;
  // Orientation 9: two matrix entries swapped (no longer a rotation).
  REQUIRE(o[8].matrix[0][0] != o[8].matrix[0][1]);
  std::swap(o[8].matrix[0][0], o[8].matrix[0][1]);
  // Orientation 14: the singular flag flipped.
  o[13].singular = !o[13].singular;
  // Orientation 22: the axis reversed (the inverse rotation; its angle is not 0 or 180).
  REQUIRE(o[21].rotation.angle_degrees % 180 != 0);
  for (exact& v : o[21].rotation.axis) v = -v;
  // The quarter-turn table (the twenty-four and group theorems): #2 made a copy of #3.
  REQUIRE(input.quarter_turns.orientations.size() == 24);
  input.quarter_turns.orientations[1].matrix = input.quarter_turns.orientations[2].matrix;
  // Grid point (90, 0, 270): one entry's sign flipped.
  auto p = std::find_if(input.grid.begin(), input.grid.end(),
                        [](const maxima_grid_point& g) { return g.degrees == std::array<int, 3>{90, 0, 270}; });
  REQUIRE(p != input.grid.end());
  p->matrix[0][1] = -p->matrix[0][1];
  REQUIRE(!p->matrix[0][1].is_zero());
  // The stated closed form: two entries of the first row swapped.
  std::swap(input.closed_form[0][1], input.closed_form[0][2]);

  scratch_dir dir("wrong");
  const std::filesystem::path script = dir.path / "wrong.mac";
  {
    std::ofstream out(script, std::ios::binary);
    out << maxima_script(input);
  }
  const maxima_result r = run_maxima(script);
  INFO("maxima output:\n" << r.output);
  const std::vector<std::string> expected_failures{
      "closed-form",         "grid/90,0,270",           "grid/combinations",       "twenty-four/distinct",
      "singularities/14",    "encodings/05/quaternion", "encodings/09/angles",     "encodings/09/quaternion",
      "encodings/09/axis-angle", "encodings/22/axis-angle", "group/closed",        "group/classes"};
  const std::vector<std::string> expected = maxima_claim_names(input);
  CHECK(r.order == expected);
  CHECK(std::set<std::string>(r.failed.begin(), r.failed.end()) ==
        std::set<std::string>(expected_failures.begin(), expected_failures.end()));
  CHECK(r.failed.size() == expected_failures.size());
  CHECK(r.summary == summary_line(expected.size(), expected_failures.size()));
}
