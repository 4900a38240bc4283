// Decodes rotproof stress vectors with Eigen's MatrixBase::eulerAngles for one axis sequence, writing a fixture CSV.
// Usage: eigen_decode SEQ < stress.csv > eigen-SEQ.csv
//   SEQ is three letters of X, Y, Z (e.g. YZX). m.eulerAngles(a0, a1, a2) returns the angles of
//   M = R_a0(e0) R_a1(e1) R_a2(e2), rotproof's intrinsic-SEQ, so stdin is
//   `rotproof vectors --stress --convention intrinsic-SEQ`. Output: family, the convention's angle
//   names, m00 ... m22; angles as Eigen returned them (radians, %.17g), the matrix as the input's text.
#include "stress_csv.hpp"

#include <Eigen/Geometry>

#include <cstdio>
#include <string>

namespace {

int axis_index(char axis) { return axis == 'X' ? 0 : axis == 'Y' ? 1 : axis == 'Z' ? 2 : -1; }

}  // namespace

int main(int argc, char** argv) {
  const std::string seq = argc == 2 ? argv[1] : "";
  if (seq.size() != 3 || axis_index(seq[0]) < 0 || axis_index(seq[1]) < 0 || axis_index(seq[2]) < 0 ||
      seq[0] == seq[1] || seq[1] == seq[2]) {
    std::fprintf(stderr, "usage: eigen_decode SEQ < stress.csv  (SEQ e.g. YZX, ZXZ)\n");
    return 2;
  }
  return real_output::decode_stress_csv("eigen_decode", [&](const std::array<double, 9>& entries, std::array<double, 3>& angles) {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = entries[std::size_t(k)];
    const Eigen::Vector3d e = m.eulerAngles(axis_index(seq[0]), axis_index(seq[1]), axis_index(seq[2]));
    angles = {e[0], e[1], e[2]};
  });
}
