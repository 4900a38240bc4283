/// @file
/// Rotations built and decoded with Eigen 3.4, as a user's code would: products of AngleAxis
/// (intrinsic: R = R_a0(t0) R_a1(t1) R_a2(t2), radians) and Matrix3d::eulerAngles.
#pragma once

#include <Eigen/Geometry>

namespace eigen_rotations {

inline Eigen::AngleAxisd about(int axis, double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)); }

/// Intrinsic a0-a1-a2 as a matrix: each rotation about the axes the previous ones turned.
inline Eigen::Matrix3d intrinsic_matrix(int a0, int a1, int a2, double t0, double t1, double t2) {
  return (about(a0, t0) * about(a1, t1) * about(a2, t2)).toRotationMatrix();
}

/// The same as a quaternion.
inline Eigen::Quaterniond intrinsic_quaternion(int a0, int a1, int a2, double t0, double t1, double t2) {
  return Eigen::Quaterniond(about(a0, t0) * about(a1, t1) * about(a2, t2));
}

/// Extrinsic a0-a1-a2 (about the fixed axes, first a0): R = R_a2(t2) R_a1(t1) R_a0(t0).
inline Eigen::Matrix3d extrinsic_matrix(int a0, int a1, int a2, double t0, double t1, double t2) {
  return (about(a2, t2) * about(a1, t1) * about(a0, t0)).toRotationMatrix();
}

}  // namespace eigen_rotations
