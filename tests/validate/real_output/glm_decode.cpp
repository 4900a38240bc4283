// Decodes rotproof stress vectors with one of glm's extractEulerAngle* functions, writing a fixture CSV.
// Usage: glm_decode FUNC < stress.csv > glm-FUNC.csv
//   FUNC is the suffix of glm::extractEulerAngleFUNC (XYZ, YXZ, XZX, XYX, YXY, YZY, ZYZ, ZXZ, XZY,
//   YZX, ZYX, ZXY). Its angles (t1, t2, t3) are those of glm::eulerAngleFUNC(t1, t2, t3) =
//   R_F0(t1) R_F1(t2) R_F2(t3): rotproof's intrinsic-FUNC with the angles in the same order
//   (`rotproof detect` agrees, and so does expected.py's own rebuild). So stdin is
//   `rotproof vectors --stress --convention intrinsic-FUNC`. The matrix is handed to glm as a
//   dmat4 (column-major: m[col][row]) with a zero translation. Output: family, the convention's
//   angle names, m00 ... m22; angles as glm returned them (radians, %.17g), the matrix as the input's text.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using extract_fn = void (*)(const glm::dmat4&, double&, double&, double&);

struct extractor {
  const char* name;
  extract_fn fn;
};

const extractor extractors[] = {
    {"XYZ", glm::extractEulerAngleXYZ<double>}, {"YXZ", glm::extractEulerAngleYXZ<double>},
    {"XZY", glm::extractEulerAngleXZY<double>}, {"YZX", glm::extractEulerAngleYZX<double>},
    {"ZYX", glm::extractEulerAngleZYX<double>}, {"ZXY", glm::extractEulerAngleZXY<double>},
    {"XZX", glm::extractEulerAngleXZX<double>}, {"XYX", glm::extractEulerAngleXYX<double>},
    {"YXY", glm::extractEulerAngleYXY<double>}, {"YZY", glm::extractEulerAngleYZY<double>},
    {"ZYZ", glm::extractEulerAngleZYZ<double>}, {"ZXZ", glm::extractEulerAngleZXZ<double>},
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

}  // namespace

int main(int argc, char** argv) {
  extract_fn fn = nullptr;
  for (const extractor& e : extractors)
    if (argc == 2 && std::string(argv[1]) == e.name) fn = e.fn;
  if (fn == nullptr) {
    std::fprintf(stderr, "usage: glm_decode XYZ|YXZ|XZY|YZX|ZYX|ZXY|XZX|XYX|YXY|YZY|ZYZ|ZXZ < stress.csv\n");
    return 2;
  }
  const char* matrix_names[9] = {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
  std::string line;
  if (!std::getline(std::cin, line)) {
    std::fprintf(stderr, "glm_decode: empty input\n");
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
    std::fprintf(stderr, "glm_decode: unexpected header: %s\n", line.c_str());
    return 1;
  }

  std::printf("family,%s,%s,%s", angle_names[0].c_str(), angle_names[1].c_str(), angle_names[2].c_str());
  for (const char* name : matrix_names) std::printf(",%s", name);
  std::printf("\n");
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) {
      std::fprintf(stderr, "glm_decode: wrong number of fields: %s\n", line.c_str());
      return 1;
    }
    glm::dmat4 m(1.0);  // identity: zero translation, bottom row 0 0 0 1
    for (int k = 0; k < 9; ++k)
      m[k % 3][k / 3] = std::strtod(fields[std::size_t(matrix_at[k])].c_str(), nullptr);  // row k/3, column k%3
    double t1 = 0, t2 = 0, t3 = 0;
    fn(m, t1, t2, t3);
    std::printf("%s,%.17g,%.17g,%.17g", fields[std::size_t(family_at)].c_str(), t1, t2, t3);
    for (int k = 0; k < 9; ++k) std::printf(",%s", fields[std::size_t(matrix_at[k])].c_str());
    std::printf("\n");
  }
  return 0;
}
