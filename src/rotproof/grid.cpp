/// @file
/// Grid enumeration, exact evaluation, and grouping of equal matrices.
#include "rotproof/grid.hpp"

#include "rotproof/exact_size_text.hpp"
#include "rotproof/parallel.hpp"
#include "rotproof/polynomial_matrix.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <list>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rotproof {

void require_grid_step(int step) {
  if (step <= 0 || step % 15 != 0 || 360 % step != 0) {
    throw std::invalid_argument("grid_triples(): step " + std::to_string(step) +
                                " must be a multiple of 15 that divides 360");
  }
}

std::vector<std::array<int, 3>> grid_triples(int step) {
  require_grid_step(step);
  std::vector<std::array<int, 3>> triples;
  for (int a = 0; a < 360; a += step)
    for (int b = 0; b < 360; b += step)
      for (int c = 0; c < 360; c += step) triples.push_back({a, b, c});
  return triples;
}

std::vector<grid_point> evaluate_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step) {
  const std::vector<std::array<int, 3>> triples = grid_triples(step);
  std::vector<grid_point> points(triples.size());
  for (std::size_t i = 0; i < triples.size(); ++i) points[i].degrees = triples[i];
  // Written in place: at step 15 a second vector to move 13,824 matrices out of cost more
  // (fresh pages, on one thread) than evaluating them.
  polynomial_matrix(m, sym).on_grid(step, [&points](std::size_t i) -> exact_matrix& { return points[i].matrix; });
  return points;
}

namespace {

// The slot of shared_grid and shared_classes: the grid of (m, sym, step), and its classes once
// asked for (with_classes).
struct grid_slot {
  std::vector<GiNaC::ex> key;
  int step;
  std::shared_ptr<const std::vector<grid_point>> grid;
  std::shared_ptr<const grid_classes> classes;  // made on first request
};

grid_slot recent_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step, bool with_classes) {
  // Two slots, most recent first: `prove` asks for its own step and for the quarter-turn grid
  // (the group theorems), then for its own step again (the grid theorem).
  constexpr std::size_t slots = 2;
  static std::mutex guard;
  static std::list<grid_slot> recent;  // splicing moves no entry
  std::vector<GiNaC::ex> key = expression_key(m, sym);
  const std::lock_guard<std::mutex> lock(guard);
  const auto same = [&](const grid_slot& e) {
    return e.step == step && e.key.size() == key.size() &&
           std::equal(key.begin(), key.end(), e.key.begin(), [](const GiNaC::ex& a, const GiNaC::ex& b) { return a.is_equal(b); });
  };
  auto found = std::find_if(recent.begin(), recent.end(), same);
  if (found != recent.end()) {
    recent.splice(recent.begin(), recent, found);
  } else {
    auto grid = std::make_shared<const std::vector<grid_point>>(evaluate_grid(m, sym, step));
    if (recent.size() == slots) recent.pop_back();
    recent.push_front(grid_slot{std::move(key), step, std::move(grid), nullptr});
  }
  grid_slot& slot = recent.front();
  if (with_classes && !slot.classes) slot.classes = std::make_shared<const grid_classes>(slot.grid);
  return grid_slot{{}, step, slot.grid, slot.classes};
}

}  // namespace

std::shared_ptr<const std::vector<grid_point>> shared_grid(const GiNaC::matrix& m, const angle_symbols& sym, int step) {
  return recent_grid(m, sym, step, false).grid;
}

std::shared_ptr<const grid_classes> shared_classes(const GiNaC::matrix& m, const angle_symbols& sym, int step) {
  return recent_grid(m, sym, step, true).classes;
}

grid_classes::grid_classes(std::shared_ptr<const std::vector<grid_point>> grid)
    : grid_(std::move(grid)), classes_(distinct_matrices(*grid_)), class_of_(grid_->size()) {
  // The points are a whole grid in grid_triples order: n^3 of them.
  int n = 1;
  while (static_cast<std::size_t>(n * n * n) < grid_->size()) ++n;
  if (static_cast<std::size_t>(n * n * n) != grid_->size() || 360 % n != 0)
    throw std::logic_error("grid_classes(): not a whole grid");
  step_ = 360 / n;
  for (std::size_t k = 0; k < classes_.size(); ++k) {
    for (const std::array<int, 3>& t : classes_[k].triples) {
      const std::optional<std::size_t> index = index_of(t);
      if (!index) throw std::logic_error("grid_classes(): not a whole grid");
      class_of_[*index] = static_cast<std::uint32_t>(k);
    }
  }
}

std::optional<std::size_t> grid_classes::index_of(const std::array<int, 3>& degrees) const {
  // The three angles read as digits base 360 / step, checked against the point found there.
  const auto n = static_cast<std::size_t>(360 / step_);
  std::array<int, 3> turns{};
  std::size_t index = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    turns[i] = ((degrees[i] % 360) + 360) % 360;
    if (turns[i] % step_ != 0) return std::nullopt;
    index = index * n + static_cast<std::size_t>(turns[i] / step_);
  }
  if (index >= grid_->size()) return std::nullopt;
  const std::array<int, 3>& found = (*grid_)[index].degrees;  // compared in place: no memcmp call
  if (found[0] != turns[0] || found[1] != turns[1] || found[2] != turns[2]) return std::nullopt;
  return index;
}

const std::vector<std::string>& grid_classes::printed() const {
  std::call_once(printed_once_, [this] {
    // Built aside and moved in: if this throws, call_once runs it again from nothing.
    std::vector<std::string> printed(classes_.size());
    parallel_for(classes_.size(), 128, [&](std::size_t k) {
      printed[k] = exact_size_text([&](std::string& out) { append_to(out, *classes_[k].matrix); });
    });
    printed_ = std::move(printed);
  });
  return printed_;
}

std::vector<matrix_class> distinct_matrices(const std::vector<grid_point>& points) {
  // Equal exact values have equal representations, so hashing and comparing representations
  // identifies them. Hashing is independent per point, and so is grouping once the points are
  // split by hash (equal matrices hash alike, so a class never spans two parts): both run over
  // the cores. The classes then come out in order of first appearance, whatever the hash.
  std::vector<std::size_t> hashes(points.size());
  parallel_for(points.size(), 512, [&](std::size_t i) { hashes[i] = structural_hash()(points[i].matrix); });
  constexpr std::size_t parts = 16;
  std::array<std::vector<std::size_t>, parts> members;  // each part's points, in order
  for (std::vector<std::size_t>& m : members) m.reserve(points.size() / parts * 2);
  for (std::size_t i = 0; i < points.size(); ++i) members[hashes[i] % parts].push_back(i);
  std::array<std::vector<matrix_class>, parts> grouped;
  parallel_for(parts, 1, [&](std::size_t part) {
    const std::vector<std::size_t>& mine = members[part];
    std::vector<matrix_class>& classes = grouped[part];
    // Off the singular set every orientation is reached twice ((a, b, c) and its mirror
    // triple), so about half the points are distinct: room for them at once.
    classes.reserve(mine.size() / 2 + 16);
    std::vector<std::size_t> first_point;  // of each class, whose hash it has
    first_point.reserve(mine.size() / 2 + 16);
    // Open addressing over a power of two of slots at most half full, each holding a class'
    // number + 1 (0 = free): no node per point to allocate and chase, as a std::unordered_map
    // made (15,000 allocations at step 15). Probed from the hash's high bits: its low bits
    // chose the part.
    std::size_t capacity = 16;
    while (capacity < 2 * mine.size()) capacity *= 2;
    std::vector<std::uint32_t> slots(capacity, 0);
    const std::size_t mask = capacity - 1;
    for (const std::size_t i : mine) {
      std::size_t slot = static_cast<std::size_t>((hashes[i] * 0x9E3779B97F4A7C15ULL) >> 32) & mask;
      for (;; slot = (slot + 1) & mask) {
        if (slots[slot] == 0) {
          slots[slot] = static_cast<std::uint32_t>(classes.size() + 1);
          classes.push_back({&points[i].matrix, {}});
          classes.back().triples.reserve(2);  // the two triples of a regular orientation, in one allocation
          classes.back().triples.push_back(points[i].degrees);
          first_point.push_back(i);
          break;
        }
        const std::size_t k = slots[slot] - 1;
        if (hashes[first_point[k]] == hashes[i] && *classes[k].matrix == points[i].matrix) {
          classes[k].triples.push_back(points[i].degrees);
          break;
        }
      }
    }
    for (matrix_class& c : classes) std::sort(c.triples.begin(), c.triples.end());
  });
  std::vector<matrix_class> classes;
  std::size_t total = 0;
  for (const std::vector<matrix_class>& part : grouped) total += part.size();
  classes.reserve(total);
  for (std::vector<matrix_class>& part : grouped)
    for (matrix_class& c : part) classes.push_back(std::move(c));
  // A class points at its first point's matrix, and the points lie in one vector: ordering the
  // pointers orders the classes by first appearance.
  std::sort(classes.begin(), classes.end(),
            [](const matrix_class& x, const matrix_class& y) { return std::less<const exact_matrix*>()(x.matrix, y.matrix); });
  return classes;
}

}  // namespace rotproof
