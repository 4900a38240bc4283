/// @file
/// Eigen's output for heading-attitude-bank: the matrix as a product of AngleAxis matrices,
/// the quaternion as a product of AngleAxis quaternions; the 15-degree grid, then 10,000
/// random triples. Usage: eigen_writer OUT.csv (angles in degrees, 17 significant digits).
#include "random_angles.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace {

void write_row(std::FILE* out, const std::array<double, 3>& deg) {
  const double to_rad = M_PI / 180;
  const Eigen::AngleAxisd heading(deg[0] * to_rad, Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd attitude(deg[1] * to_rad, Eigen::Vector3d::UnitZ());
  const Eigen::AngleAxisd bank(deg[2] * to_rad, Eigen::Vector3d::UnitX());
  const Eigen::Matrix3d m = heading.toRotationMatrix() * attitude.toRotationMatrix() * bank.toRotationMatrix();
  const Eigen::Quaterniond q = Eigen::Quaterniond(heading) * Eigen::Quaterniond(attitude) * Eigen::Quaterniond(bank);
  std::fprintf(out, "%.17g,%.17g,%.17g", deg[0], deg[1], deg[2]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) std::fprintf(out, ",%.17g", m(r, c));
  std::fprintf(out, ",%.17g,%.17g,%.17g,%.17g\n", q.w(), q.x(), q.y(), q.z());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: eigen_writer OUT.csv\n");
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (out == nullptr) return 3;
  std::fprintf(out, "heading,attitude,bank,m00,m01,m02,m10,m11,m12,m20,m21,m22,qw,qx,qy,qz\n");
  for (int h = 0; h < 360; h += 15)
    for (int a = 0; a < 360; a += 15)
      for (int b = 0; b < 360; b += 15) write_row(out, {double(h), double(a), double(b)});
  std::uint64_t state = 20240601;
  for (int i = 0; i < 10000; ++i) write_row(out, rotproof_test::next_angles(state));
  return std::fclose(out) == 0 ? 0 : 3;
}
