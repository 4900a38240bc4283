// Tests of grid enumeration, exact evaluation and grouping.
#include <catch2/catch.hpp>

#include "rotproof/grid.hpp"
#include "rotproof/convention.hpp"
#include "rotproof/polynomial_matrix.hpp"

#include <algorithm>
#include <optional>
#include <utility>

using namespace rotproof;

TEST_CASE("grid: triples in lexicographic order", "[grid]") {
  const auto t = grid_triples(90);
  REQUIRE(t.size() == 64);
  CHECK(t.front() == std::array<int, 3>{0, 0, 0});
  CHECK(t[1] == std::array<int, 3>{0, 0, 90});
  CHECK(t.back() == std::array<int, 3>{270, 270, 270});
  CHECK(grid_triples(30).size() == 1728);
  CHECK_THROWS_AS(grid_triples(7), std::invalid_argument);
  CHECK_THROWS_AS(grid_triples(0), std::invalid_argument);
  CHECK_THROWS_AS(grid_triples(20), std::invalid_argument);  // divides 360 but not a multiple of 15
}

TEST_CASE("grid: 64 exact matrices group into 24 classes of sizes 2 and 4", "[grid]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const std::vector<grid_point> grid = evaluate_grid(rotation_matrix(conv, sym), sym, 90);
  const auto classes = distinct_matrices(grid);
  REQUIRE(classes.size() == 24);
  int twos = 0, fours = 0;
  for (const auto& c : classes) {
    if (c.triples.size() == 2) ++twos;
    if (c.triples.size() == 4) ++fours;
    CHECK(std::is_sorted(c.triples.begin(), c.triples.end()));
  }
  CHECK(twos == 16);  // (h, a, b) and (h + 180, 180 - a, b + 180)
  CHECK(fours == 8);  // singular: only h +- b matters
  CHECK(classes.front().triples == std::vector<std::array<int, 3>>{{0, 0, 0}, {180, 180, 180}});
}

TEST_CASE("grid: the shared grid is kept for the same matrix and evaluated afresh for another", "[grid]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  const auto first = shared_grid(r, sym, 90);
  // A second build of the same convention's matrix (symbols are shared per name) hits the copy.
  const angle_symbols again = make_angle_symbols(conv);
  CHECK(shared_grid(rotation_matrix(conv, again), again, 90) == first);
  const std::vector<grid_point> direct = evaluate_grid(r, sym, 90);
  REQUIRE(first->size() == direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) CHECK((*first)[i].matrix == direct[i].matrix);

  GiNaC::matrix wrong = r;
  wrong(0, 1) = -wrong(0, 1);  // one sign flipped: another matrix, another grid
  const auto other = shared_grid(wrong, sym, 90);
  CHECK(other != first);
  REQUIRE((*first)[17].degrees == std::array<int, 3>{90, 0, 90});  // entry (0, 1) = sh sb = 1 there
  CHECK((*other)[17].matrix != (*first)[17].matrix);
  CHECK(shared_grid(r, sym, 45) != shared_grid(wrong, sym, 45));
}

TEST_CASE("grid: the shared grid survives one other grid asked for in between", "[grid]") {
  // prove's order: its own step, the quarter-turn grid, its own step again.
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  const auto fine = shared_grid(r, sym, 45);
  const auto coarse = shared_grid(r, sym, 90);
  CHECK(coarse != fine);
  CHECK(coarse->size() == 64);
  CHECK(shared_grid(r, sym, 45) == fine);
  CHECK(shared_grid(r, sym, 90) == coarse);
  // Two slots, not more: a third grid pushes out the least recent one.
  GiNaC::matrix wrong = r;
  wrong(0, 1) = -wrong(0, 1);
  const auto other = shared_grid(wrong, sym, 90);
  CHECK(other != coarse);
  CHECK(shared_grid(r, sym, 90) == coarse);
  CHECK(shared_grid(r, sym, 45) != fine);
  CHECK(shared_grid(r, sym, 45)->size() == fine->size());
}

TEST_CASE("grid: shared classes map every point to its matrix's class, printed once, and follow the grid", "[grid]") {
  const convention& conv = find_convention("ZYZ");
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  const auto grouped = shared_classes(r, sym, 45);
  CHECK(shared_classes(r, sym, 45) == grouped);
  CHECK(&grouped->points() == shared_grid(r, sym, 45).get());
  const std::vector<grid_point>& points = grouped->points();
  const std::vector<matrix_class>& classes = grouped->classes();
  REQUIRE(classes.size() == distinct_matrices(points).size());
  std::vector<std::size_t> members(classes.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t k = grouped->class_of(i);
    REQUIRE(k < classes.size());
    CHECK(*classes[k].matrix == points[i].matrix);
    CHECK(std::count(classes[k].triples.begin(), classes[k].triples.end(), points[i].degrees) == 1);
    ++members[k];
  }
  for (std::size_t k = 0; k < classes.size(); ++k) CHECK(members[k] == classes[k].triples.size());
  for (std::size_t i = 0; i < points.size(); i += 37) CHECK(grouped->index_of(points[i].degrees) == i);
  CHECK(grouped->index_of({-45, 360, 405}) == grouped->index_of({315, 0, 45}));
  CHECK(grouped->index_of({315, 0, 45}).has_value());
  CHECK_FALSE(grouped->index_of({0, 15, 0}).has_value());  // off the 45-degree grid
  const std::vector<std::string>& printed = grouped->printed();
  REQUIRE(printed.size() == classes.size());
  for (std::size_t k = 0; k < classes.size(); ++k) CHECK(printed[k] == to_string(*classes[k].matrix));
  CHECK(&grouped->printed() == &printed);
  // Another matrix has a grid of its own, and so classes of its own.
  GiNaC::matrix wrong = r;
  wrong(2, 2) = -wrong(2, 2);
  const auto other = shared_classes(wrong, sym, 45);
  CHECK(other != grouped);
  CHECK(other->points()[0].matrix != points[0].matrix);
}

TEST_CASE("grid: distinct matrices hash by representation, so equal values built apart meet", "[grid]") {
  // The same two matrices, one written with sqrt(6) and one as sqrt(2)*sqrt(3): one class.
  const exact root6 = exact::sqrt_of(6);
  const exact product = exact::sqrt_of(2) * exact::sqrt_of(3);
  REQUIRE(root6 == product);
  CHECK(root6.representation_hash() == product.representation_hash());
  exact_matrix a = identity_matrix();
  exact_matrix b = identity_matrix();
  a[0][1] = root6;
  b[0][1] = product;
  const std::vector<grid_point> points{{{0, 0, 0}, a}, {{0, 0, 15}, identity_matrix()}, {{0, 0, 30}, b}};
  const auto classes = distinct_matrices(points);
  REQUIRE(classes.size() == 2);
  CHECK(classes[0].triples == std::vector<std::array<int, 3>>{{0, 0, 0}, {0, 0, 30}});
  CHECK(classes[1].triples == std::vector<std::array<int, 3>>{{0, 0, 15}});
}

TEST_CASE("grid: a vanishing test agrees with direct evaluation, whatever angles it contains", "[grid]") {
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  // cos^2(attitude) alone, and the same times (1 + sin(heading)), which also vanishes at heading -90.
  const GiNaC::ex middle_only = GiNaC::pow(sym.cos[1], 2);
  const GiNaC::ex with_heading = middle_only * (1 + sym.sin[0]);
  for (const GiNaC::ex& e : {middle_only, with_heading}) {
    const exact_polynomial p(e, sym);
    vanishing_test vanishes{exact_polynomial(e, sym)};
    int zeros = 0;
    for (const auto& t : grid_triples(45)) {
      const bool direct = p.at(t).is_zero();
      REQUIRE(vanishes(t) == direct);
      zeros += direct ? 1 : 0;
    }
    // attitude 90 or 270: 2 * 8 * 8 of the 512; with the heading factor also heading 270 at the
    // 6 other attitudes and 8 banks.
    CHECK(zeros == (e.is_equal(middle_only) ? 128 : 128 + 6 * 8));
  }
  CHECK_FALSE(exact_polynomial(middle_only, sym).depends_on(0));
  CHECK(exact_polynomial(with_heading, sym).depends_on(0));
}

TEST_CASE("grid: rotation_on_words agrees with exact arithmetic and refutes wrong matrices", "[grid]") {
  const convention& conv = find_convention("XYX");
  const angle_symbols sym = make_angle_symbols(conv);
  const std::vector<grid_point> points = evaluate_grid(rotation_matrix(conv, sym), sym, 45);
  const exact_matrix identity = identity_matrix();
  auto exact_verdict = [&](const exact_matrix& m) { return transpose(m) * m == identity && determinant(m) == exact(1); };
  std::size_t checked = 0;
  for (std::size_t i = 0; i < points.size(); i += 7) {
    const exact_matrix& m = points[i].matrix;
    INFO(to_string(m));
    REQUIRE(rotation_on_words(m).has_value());
    CHECK(*rotation_on_words(m));
    // Each kind of wrong matrix, refuted on words exactly as exact arithmetic refutes it.
    exact_matrix flipped = m;
    flipped[0][1] = -flipped[0][1];
    exact_matrix reflected = m;
    for (exact& e : reflected[2]) e = -e;
    exact_matrix scaled = m;
    for (auto& row : scaled)
      for (exact& e : row) e = e * rational(1, 2);
    exact_matrix swapped = m;
    std::swap(swapped[0], swapped[1]);  // orthogonal, det -1
    for (const exact_matrix* wrong : {&flipped, &reflected, &scaled, &swapped}) {
      const std::optional<bool> on_words = rotation_on_words(*wrong);
      REQUIRE(on_words.has_value());
      CHECK(*on_words == exact_verdict(*wrong));
    }
    CHECK_FALSE(*rotation_on_words(reflected));
    CHECK_FALSE(*rotation_on_words(swapped));
    ++checked;
  }
  CHECK(checked > 50);
  // The sign of the determinant is read from one component of r0 x r1: on the step-15 grid,
  // with any one row negated (orthogonal, det -1), every such matrix must be refuted, whichever
  // component of the last row is the first that is not 0.
  const std::vector<grid_point> fine = evaluate_grid(rotation_matrix(conv, sym), sym, 15);
  std::array<std::size_t, 3> leading{};  // how often r2's first non-zero component is 0, 1, 2
  for (std::size_t i = 0; i < fine.size(); i += 13) {
    const exact_matrix& m = fine[i].matrix;
    INFO(to_string(m));
    REQUIRE(rotation_on_words(m) == std::optional<bool>(true));
    for (std::size_t row = 0; row < 3; ++row) {
      exact_matrix negated = m;
      for (exact& e : negated[row]) e = -e;
      CHECK(rotation_on_words(negated) == std::optional<bool>(false));
    }
    for (std::size_t j = 0; j < 3; ++j)
      if (!m[2][j].is_zero()) {
        ++leading[j];
        break;
      }
  }
  CHECK(leading[0] > 0);
  CHECK(leading[1] > 0);
  CHECK(leading[2] > 0);
  // Any fast form of Q(sqrt 2, sqrt 3) is on words, over 3 too; entries with t or off the fast
  // form are left to exact arithmetic.
  exact_matrix third = identity;
  third[0][0] = rational(1, 3);
  CHECK(rotation_on_words(third) == std::optional<bool>(false));
  exact_matrix root5 = identity;
  root5[2][2] = exact::sqrt_of(5);
  CHECK_FALSE(rotation_on_words(root5).has_value());
  exact_matrix nested = identity;
  nested[1][1] = exact::nested_root();
  CHECK_FALSE(rotation_on_words(nested).has_value());
  CHECK(rotation_on_words(identity) == std::optional<bool>(true));
}

TEST_CASE("grid: on_grid (machine words where it can) agrees with exact evaluation at each triple", "[grid]") {
  // Every convention's matrix takes the machine-word path; a matrix with a coefficient of 1/3
  // and one with a coefficient of 2^40 cannot, and must still agree with exact evaluation.
  const convention& conv = find_convention("extrinsic-XYX");
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  GiNaC::matrix third = r;
  third(1, 2) = r(1, 2) * GiNaC::numeric(1, 3);
  GiNaC::matrix large = r;
  large(2, 0) = r(2, 0) * GiNaC::numeric(1L << 40) + r(0, 0);
  const std::vector<std::array<int, 3>> triples = grid_triples(30);
  for (const GiNaC::matrix* m : std::array<const GiNaC::matrix*, 3>{&r, &third, &large}) {
    const polynomial_matrix p(*m, sym);
    const std::vector<exact_matrix> grid = p.on_grid(30);
    REQUIRE(grid.size() == triples.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < triples.size(); ++i)
      if (grid[i] != p.at(triples[i])) ++differ;
    CHECK(differ == 0);
  }
  CHECK(polynomial_matrix(third, sym).on_grid(30)[5] != polynomial_matrix(r, sym).on_grid(30)[5]);
  // from_parts reduces, and keeps a value too large for the fast form exactly.
  CHECK(exact::from_parts({6, 0, 2, 0, 0, 0, 0, 0}, 4) == rational(3, 2) + exact::sqrt_of(3) * rational(1, 2));
  CHECK(exact::from_parts({1L << 60, 0, 0, 0, 0, 0, 0, 0}, 1) == exact(1L << 30) * exact(1L << 30));
  CHECK_THROWS_AS(exact::from_parts({1, 0, 0, 0, 0, 0, 0, 0}, 0), std::domain_error);
  CHECK_THROWS_AS(exact::from_parts({1, 0, 0, 0, 0, 0, 0, 0}, -2), std::domain_error);
}

TEST_CASE("grid: on_grid's machine-word sums fall back when scales differ or denominators grow", "[grid]") {
  // A term over 2^50 (the common denominator would pass 2^56) and a term over 2^9 beside terms
  // over small powers of two (a shift of more than 8 bits): both leave the word path, and the
  // grid still equals exact evaluation.
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  const GiNaC::matrix r = rotation_matrix(conv, sym);
  GiNaC::matrix tiny = r;
  tiny(0, 0) = r(0, 0) * GiNaC::numeric(1, 1L << 50);
  GiNaC::matrix spread = r;
  spread(1, 1) = r(1, 1) + sym.cos[0] * sym.sin[2] * GiNaC::numeric(1, 512);
  const std::vector<std::array<int, 3>> triples = grid_triples(45);
  for (const GiNaC::matrix* m : std::array<const GiNaC::matrix*, 2>{&tiny, &spread}) {
    const polynomial_matrix p(*m, sym);
    const std::vector<exact_matrix> grid = p.on_grid(45);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < triples.size(); ++i)
      if (grid[i] != p.at(triples[i])) ++differ;
    CHECK(differ == 0);
  }
}

TEST_CASE("grid: on_grid agrees with exact evaluation for every convention", "[grid]") {
  // The grid is what the table and the encodings theorem read as "the symbolic matrix at these
  // angles": checked against direct exact evaluation for all 24 conventions, active and
  // passive, at step 30. Each Euler matrix has a column free of its third angle and a row free
  // of its first, which on_grid evaluates once and copies.
  const std::vector<std::array<int, 3>> triples = grid_triples(30);
  std::size_t conventions = 0;
  for (const convention& base : all_conventions()) {
    for (const bool passive : {false, true}) {
      const convention conv = find_convention(base.id, passive);
      const angle_symbols sym = make_angle_symbols(conv);
      const polynomial_matrix p(rotation_matrix(conv, sym), sym);
      const std::vector<exact_matrix> grid = p.on_grid(30);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < triples.size(); ++i)
        if (grid[i] != p.at(triples[i])) ++differ;
      INFO(conv.full_id());
      CHECK(differ == 0);
      ++conventions;
    }
  }
  CHECK(conventions == 48);
}

TEST_CASE("grid: rotation_on_words leaves large numerators to exact arithmetic", "[grid]") {
  // An entry near 2^55: its square overflows a word, so the words path must decline (and
  // exact arithmetic refutes the matrix).
  exact_matrix m = identity_matrix();
  m[0][0] = exact(1L << 55);
  CHECK_FALSE(rotation_on_words(m).has_value());
  exact_matrix near_limit = identity_matrix();
  near_limit[0][0] = rational(1, 1L << 13);  // the 1s scale to 2^13, just inside the words
  CHECK(rotation_on_words(near_limit) == std::optional<bool>(false));
}

TEST_CASE("grid: on_grid's shared entries agree with exact evaluation for a matrix of odd shapes", "[grid]") {
  // Beyond the Euler shapes (a column free of the third angle, a row free of the first): an
  // entry free of the middle angle, a constant, an entry of the first angle alone, and one free
  // of the first or of the third angle but beyond the fast form must come out right too.
  const convention& conv = heading_attitude_bank();
  const angle_symbols sym = make_angle_symbols(conv);
  GiNaC::matrix odd = rotation_matrix(conv, sym);
  odd(0, 0) = sym.cos[0] * sym.sin[2];  // free of the middle angle
  odd(0, 1) = 3;                         // a constant
  odd(1, 1) = sym.sin[0];                // the first angle alone
  odd(2, 2) = sym.cos[2] * sym.cos[1];   // free of the first angle
  // Free of the first angle and beyond the fast form (a denominator of 3^40): not shared
  // between threads, evaluated at every triple.
  odd(2, 1) = sym.sin[2] * sym.cos[1] * GiNaC::pow(GiNaC::numeric(3), -40);
  // Free of the third angle and beyond the fast form: made afresh for each matrix, not copied
  // from the one value per (first, second) angle that the fast form shares.
  odd(1, 0) = sym.sin[1] * sym.cos[0] * GiNaC::pow(GiNaC::numeric(3), -40);
  const polynomial_matrix p(odd, sym);
  const std::vector<exact_matrix> grid = p.on_grid(30);
  const std::vector<std::array<int, 3>> triples = grid_triples(30);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < triples.size(); ++i)
    if (grid[i] != p.at(triples[i])) ++differ;
  CHECK(differ == 0);
  CHECK_FALSE(grid[5][2][1].in_fast_form());
  CHECK_FALSE(grid[1 * 144 + 1 * 12 + 1][1][0].in_fast_form());  // at (30, 30, 30)
}

TEST_CASE("grid: distinct classes come in order of first appearance, each point in exactly one", "[grid]") {
  // Grouping runs on parts of the points split by hash; the result must not show it.
  const convention& conv = find_convention("extrinsic-ZYX");
  const angle_symbols sym = make_angle_symbols(conv);
  const std::vector<grid_point> grid = evaluate_grid(rotation_matrix(conv, sym), sym, 30);
  const std::vector<matrix_class> classes = distinct_matrices(grid);
  const auto index_of = [](const std::array<int, 3>& t) {
    return static_cast<std::size_t>(((t[0] / 30) * 12 + t[1] / 30) * 12 + t[2] / 30);
  };
  std::size_t points = 0;
  std::size_t previous_first = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const matrix_class& c = classes[k];
    REQUIRE(!c.triples.empty());
    CHECK(std::is_sorted(c.triples.begin(), c.triples.end()));
    const std::size_t first = index_of(c.triples.front());
    if (k > 0) CHECK(first > previous_first);
    previous_first = first;
    CHECK(c.matrix == &grid[first].matrix);
    for (const auto& t : c.triples) CHECK(grid[index_of(t)].matrix == *c.matrix);
    points += c.triples.size();
  }
  CHECK(points == grid.size());
  for (std::size_t k = 1; k < classes.size(); ++k) CHECK(*classes[k].matrix != *classes[k - 1].matrix);
}
