// Decodes rotproof stress vectors with Eigen's MatrixBase::eulerAngles for one axis sequence, writing a fixture CSV.
// Usage: eigen_decode SEQ < stress.csv > eigen-SEQ.csv
//   SEQ is three letters of X, Y, Z (e.g. YZX). m.eulerAngles(a0, a1, a2) returns the angles of
//   M = R_a0(e0) R_a1(e1) R_a2(e2), rotproof's intrinsic-SEQ, so stdin is
//   `rotproof vectors --stress --convention intrinsic-SEQ`. Output: family, the convention's angle
//   names, m00 ... m22; angles as Eigen returned them (radians, %.17g), the matrix as the input's text.
#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

int axis_index(char axis) { return axis == 'X' ? 0 : axis == 'Y' ? 1 : axis == 'Z' ? 2 : -1; }

}  // namespace

int main(int argc, char** argv) {
  const std::string seq = argc == 2 ? argv[1] : "";
  if (seq.size() != 3 || axis_index(seq[0]) < 0 || axis_index(seq[1]) < 0 || axis_index(seq[2]) < 0 ||
      seq[0] == seq[1] || seq[1] == seq[2]) {
    std::fprintf(stderr, "usage: eigen_decode SEQ < stress.csv  (SEQ e.g. YZX, ZXZ)\n");
    return 2;
  }
  const char* matrix_names[9] = {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  std::string line;
  if (!std::getline(std::cin, line)) {
    std::fprintf(stderr, "eigen_decode: empty input\n");
    return 1;
  }
  const std::vector<std::string> header = split(line);
  int family_at = -1;
  int matrix_at[9] = {-1, -1, -1, -1, -1, -1, -1, -1, -1};
  std::vector<std::string> angle_names;
  for (int i = 0; i < int(header.size()); ++i) {
    const std::string& name = header[std::size_t(i)];
    bool is_matrix = false;
    for (int k = 0; k < 9; ++k)
      if (name == matrix_names[k]) matrix_at[k] = i, is_matrix = true;
    if (name == "family")
      family_at = i;
    else if (!is_matrix && name != "qw" && name != "qx" && name != "qy" && name != "qz")
      angle_names.push_back(name);
  }
  for (int k = 0; k < 9; ++k)
    if (matrix_at[k] < 0) family_at = -1;
  if (family_at < 0 || angle_names.size() != 3) {
    std::fprintf(stderr, "eigen_decode: unexpected header: %s\n", line.c_str());
    return 1;
  }

  std::printf("family,%s,%s,%s", angle_names[0].c_str(), angle_names[1].c_str(), angle_names[2].c_str());
  for (const char* name : matrix_names) std::printf(",%s", name);
  std::printf("\n");
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) {
      std::fprintf(stderr, "eigen_decode: wrong number of fields: %s\n", line.c_str());
      return 1;
    }
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = std::strtod(fields[std::size_t(matrix_at[k])].c_str(), nullptr);
    const Eigen::Vector3d e = m.eulerAngles(axis_index(seq[0]), axis_index(seq[1]), axis_index(seq[2]));
    std::printf("%s,%.17g,%.17g,%.17g", fields[std::size_t(family_at)].c_str(), e[0], e[1], e[2]);
    for (int k = 0; k < 9; ++k) std::printf(",%s", fields[std::size_t(matrix_at[k])].c_str());
    std::printf("\n");
  }
  return 0;
}
