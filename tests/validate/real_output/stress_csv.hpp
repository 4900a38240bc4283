// Reads `rotproof vectors --stress` CSV on stdin and writes a decoder's fixture CSV on stdout: shared by the C++ decoders.
// decode_stress_csv(program, decode): decode(m, angles) gets each row's matrix (row-major) and
// fills the three angles; the output has family, the input's angle names, m00 ... m22, the angles
// as %.17g and the matrix as the input's text. Returns the exit status (1 for unexpected input).
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace real_output {

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

template <class Decode>
int decode_stress_csv(const char* program, Decode&& decode) {
  const char* matrix_names[9] = {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  std::string line;
  if (!std::getline(std::cin, line)) {
    std::fprintf(stderr, "%s: empty input\n", program);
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
    else if (!is_matrix && name != "qw" && name != "qx" && name != "qy" && name != "qz" && name != "axis_x" &&
             name != "axis_y" && name != "axis_z" && name != "angle")
      angle_names.push_back(name);
  }
  for (int k = 0; k < 9; ++k)
    if (matrix_at[k] < 0) family_at = -1;
  if (family_at < 0 || angle_names.size() != 3) {
    std::fprintf(stderr, "%s: unexpected header: %s\n", program, line.c_str());
    return 1;
  }

  std::printf("family,%s,%s,%s", angle_names[0].c_str(), angle_names[1].c_str(), angle_names[2].c_str());
  for (const char* name : matrix_names) std::printf(",%s", name);
  std::printf("\n");
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) {
      std::fprintf(stderr, "%s: wrong number of fields: %s\n", program, line.c_str());
      return 1;
    }
    std::array<double, 9> m{};
    for (std::size_t k = 0; k < 9; ++k) m[k] = std::strtod(fields[std::size_t(matrix_at[k])].c_str(), nullptr);
    std::array<double, 3> angles{};
    decode(m, angles);
    std::printf("%s,%.17g,%.17g,%.17g", fields[std::size_t(family_at)].c_str(), angles[0], angles[1], angles[2]);
    for (int k = 0; k < 9; ++k) std::printf(",%s", fields[std::size_t(matrix_at[k])].c_str());
    std::printf("\n");
  }
  return 0;
}

}  // namespace real_output
