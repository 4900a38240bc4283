/// @file
/// glm's output for heading-attitude-bank: eulerAngleYZX as a 4x4 homogeneous matrix (glm is
/// column-major: m[col][row]) with a translation, angles in radians; the 15-degree grid, then
/// 10,000 random triples. Usage: glm_writer OUT.csv
#define GLM_ENABLE_EXPERIMENTAL
#include "random_angles.hpp"

#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/transform.hpp>

#include <cmath>
#include <cstdio>

namespace {

void write_row(std::FILE* out, const std::array<double, 3>& deg, int index) {
  const double h = glm::radians(deg[0]), a = glm::radians(deg[1]), b = glm::radians(deg[2]);
  // A model matrix as an engine builds it: translate * rotate.
  const glm::dmat4 m = glm::translate(glm::dvec3(index % 7, -1.5, 2.25)) * glm::eulerAngleYZX(h, a, b);
  std::fprintf(out, "%.17g,%.17g,%.17g", h, a, b);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) std::fprintf(out, ",%.17g", m[c][r]);
  std::fprintf(out, "\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: glm_writer OUT.csv\n");
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (out == nullptr) return 3;
  std::fprintf(out, "heading,attitude,bank");
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) std::fprintf(out, ",m%d%d", r, c);
  std::fprintf(out, "\n");
  int index = 0;
  for (int h = 0; h < 360; h += 15)
    for (int a = 0; a < 360; a += 15)
      for (int b = 0; b < 360; b += 15) write_row(out, {double(h), double(a), double(b)}, index++);
  std::uint64_t state = 20240602;
  for (int i = 0; i < 10000; ++i) write_row(out, rotproof_test::next_angles(state), index++);
  return std::fclose(out) == 0 ? 0 : 3;
}
