/// @file
/// Convention detection: every candidate tried on every row until it fails, in parallel blocks.
#include "validate/detect.hpp"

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

}  // namespace

detect_result detect_conventions(const std::string& path, double tolerance, unsigned threads) {
  std::vector<candidate> candidates;
  for (bool degrees : {true, false})
    for (bool passive : {false, true})
      for (const convention& base : all_conventions()) {
        convention c = base;
        c.passive = passive;
        candidates.push_back(candidate{c, make_fast_convention(c), degrees});
      }
  std::bitset<max_candidates> alive;
  for (std::size_t i = 0; i < candidates.size(); ++i) alive.set(i);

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
        // Each block starts from every candidate (blocks run in parallel); the merge intersects.
        std::bitset<max_candidates> block_alive;
        for (std::size_t i = 0; i < candidates.size(); ++i) block_alive.set(i);
        for (const row& r : rows) {
          if (block_alive.none()) break;
          for (std::size_t i = 0; i < candidates.size(); ++i)
            if (block_alive.test(i) && !fits_row(candidates[i], r, s, tolerance)) block_alive.reset(i);
        }
        const long count = static_cast<long>(rows.size());
        return [&alive, &result, block_alive, count](long) {
          alive &= block_alive;
          result.rows += count;
        };
      });
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (alive.test(i)) result.fits.push_back(detect_fit{candidates[i].conv, candidates[i].degrees});
  return result;
}

}  // namespace rotproof::validate
