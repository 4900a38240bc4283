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
#include "stress_csv.hpp"

#include <glm/gtx/euler_angles.hpp>

#include <cstdio>
#include <string>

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

}  // namespace

int main(int argc, char** argv) {
  extract_fn fn = nullptr;
  for (const extractor& e : extractors)
    if (argc == 2 && std::string(argv[1]) == e.name) fn = e.fn;
  if (fn == nullptr) {
    std::fprintf(stderr, "usage: glm_decode XYZ|YXZ|XZY|YZX|ZYX|ZXY|XZX|XYX|YXY|YZY|ZYZ|ZXZ < stress.csv\n");
    return 2;
  }
  return real_output::decode_stress_csv("glm_decode", [&](const std::array<double, 9>& entries, std::array<double, 3>& angles) {
    glm::dmat4 m(1.0);  // identity: zero translation, bottom row 0 0 0 1
    for (int k = 0; k < 9; ++k) m[k % 3][k / 3] = entries[std::size_t(k)];  // glm is column-major: m[col][row]
    fn(m, angles[0], angles[1], angles[2]);
  });
}
