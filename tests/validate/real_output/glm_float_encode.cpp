// glm in single precision, as a game engine builds its matrices: heading-attitude-bank rows of `rotproof vectors` re-encoded by glm::eulerAngleYZX<float>.
// Usage: glm_float_encode < vectors.csv > float.csv
//   stdin: `rotproof vectors` CSV (heading, attitude, bank in degrees first). Output: the same
//   angles and glm's float matrix (m00 ... m22, row-major, each printed with %.9g, which a
//   float reads back exactly). validate then fails the rows float rounding moves by more than
//   the tolerance, each with the cause float32-output, and passes all of them at 1e-6.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

int main() {
  std::string line;
  if (!std::getline(std::cin, line) || line.rfind("heading,attitude,bank,", 0) != 0) {
    std::fprintf(stderr, "glm_float_encode: expected a header starting heading,attitude,bank\n");
    return 1;
  }
  std::printf("heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22\n");
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    char* end = nullptr;
    double deg[3];
    for (double& d : deg) {
      d = std::strtod(p, &end);
      p = end + 1;  // past the comma
    }
    const float to_rad = static_cast<float>(M_PI / 180);
    const glm::mat4 m = glm::eulerAngleYZX(static_cast<float>(deg[0]) * to_rad, static_cast<float>(deg[1]) * to_rad,
                                           static_cast<float>(deg[2]) * to_rad);
    std::printf("%.17g,%.17g,%.17g", deg[0], deg[1], deg[2]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) std::printf(",%.9g", static_cast<double>(m[c][r]));  // glm is column-major: m[col][row]
    std::printf("\n");
  }
  return 0;
}
