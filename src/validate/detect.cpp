/// @file
/// Convention detection: every candidate tried on every row until it fails, in parallel blocks
/// of a file or of arrays.
#include "validate/detect.hpp"

#include "validate/array_rows.hpp"
#include "validate/arrays.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/input_error.hpp"
#include "validate/validation.hpp"

#include <bitset>
#include <cmath>
#include <memory>

namespace rotproof::validate {
namespace {

struct candidate {
  convention conv;
  fast_convention fc;
  bool degrees;
};

constexpr std::size_t max_candidates = 96;  // 24 conventions x active/passive x deg/rad

bool fits_row(const candidate& c, const row& r, const schema& s, double tol) {
  std::array<double, 3> a{r.v[0], r.v[1], r.v[2]};
  if (c.degrees)
    for (double& x : a) x *= degrees_to_radians;
  if (s.matrix_size != 0) {
    const mat3 m = matrix_from_angles(c.fc, a);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!(std::fabs(m[static_cast<std::size_t>(3 * i + j)] - r.v[static_cast<std::size_t>(matrix_slot(i, j))]) <= tol))
          return false;
  }
  if (s.has_quaternion) {
    const quat q = quaternion_from_angles(c.fc, a);
    bool plus = true, minus = true;
    for (std::size_t i = 0; i < 4; ++i) {
      plus = plus && std::fabs(q[i] - r.v[slot_qw + i]) <= tol;
      minus = minus && std::fabs(q[i] + r.v[slot_qw + i]) <= tol;
    }
    if (!plus && !minus) return false;
  }
  return true;
}

// The candidates still alive after rows: every one at first, each dropped at the first row it
// does not fit. Blocks of rows are filtered on their own (in parallel) and intersected in order.
class candidate_filter {
 public:
  candidate_filter() {
    for (bool degrees : {true, false})
      for (bool passive : {false, true})
        for (const convention& base : all_conventions()) {
          convention c = base;
          c.passive = passive;
          candidates_.push_back(candidate{c, make_fast_convention(c), degrees});
        }
    alive_ = every();
  }
  std::bitset<max_candidates> every() const {
    std::bitset<max_candidates> all;
    for (std::size_t i = 0; i < candidates_.size(); ++i) all.set(i);
    return all;
  }
  // Drops from alive the candidates that do not fit r.
  void filter(const row& r, const schema& s, double tolerance, std::bitset<max_candidates>& alive) const {
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      if (alive.test(i) && !fits_row(candidates_[i], r, s, tolerance)) alive.reset(i);
  }
  void intersect(const std::bitset<max_candidates>& block) { alive_ &= block; }
  std::vector<detect_fit> fits() const {
    std::vector<detect_fit> out;
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      if (alive_.test(i)) out.push_back(detect_fit{candidates_[i].conv, candidates_[i].degrees});
    return out;
  }

 private:
  std::vector<candidate> candidates_;
  std::bitset<max_candidates> alive_;
};

}  // namespace

detect_result detect_conventions(const std::string& path, double tolerance, unsigned threads) {
  candidate_filter filter;
  detect_result result;
  schema s;
  input_format format = input_format::csv;
  const row_stream stream{path, angle_naming{{}, true}, threads, {}};
  s = for_each_row_block(
      stream, format,
      [&](const schema& sc) {
        if (!sc.has_angles)
          throw input_error(1, 0, "detect needs three angle columns besides the matrix or quaternion columns");
        if (sc.matrix_size == 0 && !sc.has_quaternion)
          throw input_error(1, 0, "detect needs a matrix (m00 ... m22) or a quaternion (qw qx qy qz)");
        s = sc;
        result.angle_names = sc.angle_names;
      },
      [&](std::vector<row>&& rows) -> merge_step {
        std::bitset<max_candidates> block_alive = filter.every();
        for (const row& r : rows) {
          if (block_alive.none()) break;
          filter.filter(r, s, tolerance, block_alive);
        }
        const long count = static_cast<long>(rows.size());
        return [&filter, &result, block_alive, count](long) {
          filter.intersect(block_alive);
          result.rows += count;
        };
      });
  result.fits = filter.fits();
  return result;
}

detect_result detect_arrays(const rotation_arrays& input, double tolerance, unsigned threads) {
  if (input.angles == nullptr) throw array_error("detect needs angles besides the matrices or quaternions");
  if (input.matrices == nullptr && input.quaternions == nullptr)
    throw array_error("detect needs matrices or quaternions besides the angles");
  // The angle names are the default convention's; detect tries every convention on them.
  const schema s = array_schema(input, convention{});
  candidate_filter filter;
  detect_result result;
  result.angle_names = {"angle0", "angle1", "angle2"};
  for_each_array_chunk(input.rows, threads, [&](long begin, long end) -> merge_step {
    std::bitset<max_candidates> block_alive = filter.every();
    row r;
    for (long i = begin; i < end && block_alive.any(); ++i) {
      gather_row(input, s, i, r);
      filter.filter(r, s, tolerance, block_alive);
    }
    const long count = end - begin;
    return [&filter, &result, block_alive, count](long) {
      filter.intersect(block_alive);
      result.rows += count;
    };
  });
  result.fits = filter.fits();
  return result;
}

}  // namespace rotproof::validate
