/// @file
/// Rotations built and decoded with glm 0.9.9 (double precision), as a user's code would:
/// glm::eulerAngleXYZ and its siblings (dmat4), glm::extractEulerAngleXYZ and its siblings, and the
/// quaternion's Euler angles (glm::dquat(dvec3), glm::eulerAngles).
#pragma once

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <array>
#include <string>

namespace glm_rotations {

using build_fn = glm::dmat4 (*)(const double&, const double&, const double&);
using extract_fn = void (*)(const glm::dmat4&, double&, double&, double&);

/// One of glm's twelve axis sequences: eulerAngleSEQ(t1, t2, t3) builds R_S0(t1) R_S1(t2) R_S2(t3)
/// (rotproof's intrinsic-SEQ, the angles in the same order), extractEulerAngleSEQ decodes it.
struct sequence {
  const char* name;
  build_fn build;
  extract_fn extract;
};

inline const std::array<sequence, 12>& sequences() {
  static const std::array<sequence, 12> all{{
      {"XYZ", glm::eulerAngleXYZ<double>, glm::extractEulerAngleXYZ<double>},
      {"YXZ", glm::eulerAngleYXZ<double>, glm::extractEulerAngleYXZ<double>},
      {"XZY", glm::eulerAngleXZY<double>, glm::extractEulerAngleXZY<double>},
      {"YZX", glm::eulerAngleYZX<double>, glm::extractEulerAngleYZX<double>},
      {"ZYX", glm::eulerAngleZYX<double>, glm::extractEulerAngleZYX<double>},
      {"ZXY", glm::eulerAngleZXY<double>, glm::extractEulerAngleZXY<double>},
      {"XZX", glm::eulerAngleXZX<double>, glm::extractEulerAngleXZX<double>},
      {"XYX", glm::eulerAngleXYX<double>, glm::extractEulerAngleXYX<double>},
      {"YXY", glm::eulerAngleYXY<double>, glm::extractEulerAngleYXY<double>},
      {"YZY", glm::eulerAngleYZY<double>, glm::extractEulerAngleYZY<double>},
      {"ZYZ", glm::eulerAngleZYZ<double>, glm::extractEulerAngleZYZ<double>},
      {"ZXZ", glm::eulerAngleZXZ<double>, glm::extractEulerAngleZXZ<double>},
  }};
  return all;
}

/// glm's decoders, called as a user calls them: the three angles through references, returned
/// as an array in the order glm names them (t1, t2, t3).
inline std::array<double, 3> extract(extract_fn fn, const glm::dmat4& m) {
  std::array<double, 3> t{};
  fn(m, t[0], t[1], t[2]);
  return t;
}

inline std::string intrinsic(const sequence& s) { return std::string("intrinsic-") + s.name; }

}  // namespace glm_rotations
