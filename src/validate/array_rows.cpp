/// @file
/// Shape checks, the gather of one row, and the chunked parallel walk over arrays.
#include "validate/array_rows.hpp"

#include "rotproof/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace rotproof::validate {
namespace {

// Rows per chunk: enough that the hand-over costs nothing, few enough that both cores share
// even a small input.
constexpr long chunk_rows = 4096;

// Copies k values of row i of an array into the row's slots, each checked finite.
void take(const double* data, const char* name, long i, int k, const int* slots, row& r) {
  const double* src = data + static_cast<std::ptrdiff_t>(i) * k;
  for (int j = 0; j < k; ++j) {
    const double x = src[j];
    if (!std::isfinite(x))
      throw array_error(fmt::format("{}[{}, {}] is {} (expected a finite number)", name, i, j, std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"));
    r.v[static_cast<std::size_t>(slots[j])] = x;
  }
}

// Where each array column goes, per layout.
struct slot_maps {
  int angles[3] = {slot_angle0, slot_angle0 + 1, slot_angle0 + 2};
  int m3_rows[9], m3_cols[9], m4_rows[16], m4_cols[16];
  int q_first[4] = {slot_qw, slot_qw + 1, slot_qw + 2, slot_qw + 3};
  int q_last[4] = {slot_qw + 1, slot_qw + 2, slot_qw + 3, slot_qw};
  int axis_angle[4] = {slot_axis_x, slot_axis_x + 1, slot_axis_x + 2, slot_axis_angle};
  slot_maps() {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        m4_rows[4 * r + c] = matrix_slot(r, c);
        m4_cols[4 * c + r] = matrix_slot(r, c);
        if (r < 3 && c < 3) {
          m3_rows[3 * r + c] = matrix_slot(r, c);
          m3_cols[3 * c + r] = matrix_slot(r, c);
        }
      }
  }
};
const slot_maps maps;

}  // namespace

schema array_schema(const rotation_arrays& input, const convention& conv) {
  if (input.rows <= 0) throw array_error(fmt::format("no rows to check (rows = {})", input.rows));
  if (input.matrices != nullptr && input.matrix_size != 3 && input.matrix_size != 4)
    throw array_error(fmt::format("matrix size {} (expected 3 for 3x3 or 4 for 4x4 matrices)", input.matrix_size));
  schema s;
  s.angle_names = conv.angle_names;
  s.has_angles = input.angles != nullptr;
  s.matrix_size = input.matrices != nullptr ? input.matrix_size : 0;
  s.has_quaternion = input.quaternions != nullptr;
  s.has_axis_angle = input.axis_angles != nullptr;
  s.has_family = input.families != nullptr;
  if (s.matrix_size == 0 && !s.has_quaternion && !s.has_axis_angle)
    throw array_error(s.has_angles ? "nothing to check: angles alone; give matrices, quaternions or axis-angles too"
                                   : "nothing to check: give angles, matrices, quaternions or axis-angles");
  return s;
}

void gather_row(const rotation_arrays& input, const schema& s, long i, row& r) {
  r.line = i;
  if (s.has_angles) take(input.angles, "angles", i, 3, maps.angles, r);
  if (s.matrix_size == 3)
    take(input.matrices, "matrices", i, 9, input.layout == matrix_layout::row_major ? maps.m3_rows : maps.m3_cols, r);
  if (s.matrix_size == 4)
    take(input.matrices, "matrices", i, 16, input.layout == matrix_layout::row_major ? maps.m4_rows : maps.m4_cols, r);
  if (s.has_quaternion)
    take(input.quaternions, "quaternions", i, 4,
         input.quaternion_order == quaternion_layout::scalar_first ? maps.q_first : maps.q_last, r);
  if (s.has_axis_angle) take(input.axis_angles, "axis_angles", i, 4, maps.axis_angle, r);
  if (input.families != nullptr) r.family = input.families[i];
}

void for_each_array_chunk(long rows, unsigned threads, const std::function<merge_step(long begin, long end)>& per_chunk) {
  const std::size_t workers = threads == 0 ? thread_budget() : threads;
  // Many chunks in flight: a helper thread descheduled on a busy machine holds up only its own
  // chunk, while the others go on (the outcomes kept per chunk are few, memory stays small).
  const std::size_t in_flight = 8 * workers;
  // Each slot holds the range it was given and, once worked on, its merge step.
  struct chunk {
    long begin = 0, end = 0;
    merge_step merge;
  };
  std::vector<chunk> slots(in_flight);
  long next = 0;
  ordered_pipeline(
      workers, in_flight,
      [&](std::size_t slot) {
        if (next >= rows) return false;
        slots[slot].begin = next;
        next = std::min(rows, next + chunk_rows);
        slots[slot].end = next;
        return true;
      },
      [&](std::size_t slot) { slots[slot].merge = per_chunk(slots[slot].begin, slots[slot].end); },
      [&](std::size_t slot) {
        merge_step merge = std::move(slots[slot].merge);
        slots[slot].merge = nullptr;
        merge(0);
      });
}

}  // namespace rotproof::validate
