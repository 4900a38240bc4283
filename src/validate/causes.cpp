/// @file
/// Ids, titles and measure names of the causes.
#include "validate/causes.hpp"

namespace rotproof::validate {

const char* cause_id(cause_kind kind) {
  switch (kind) {
    case cause_kind::transposed_matrix: return "transposed-matrix";
    case cause_kind::conjugate_quaternion: return "conjugate-quaternion";
    case cause_kind::quaternion_xyzw: return "quaternion-xyzw";
    case cause_kind::degrees_as_radians: return "degrees-as-radians";
    case cause_kind::radians_as_degrees: return "radians-as-degrees";
    case cause_kind::inverse_rotation: return "inverse-rotation";
    case cause_kind::reversed_order: return "reversed-order";
    case cause_kind::another_convention: return "another-convention";
    case cause_kind::pole_snapped: return "pole-snapped";
    case cause_kind::free_angle_forced_to_zero: return "free-angle-forced-to-zero";
    case cause_kind::precision_lost_at_pole: return "precision-lost-at-pole";
    case cause_kind::reflection: return "reflection";
    case cause_kind::uniform_scale: return "uniform-scale";
    case cause_kind::quaternion_not_normalised: return "quaternion-not-normalised";
    case cause_kind::axis_not_normalised: return "axis-not-normalised";
    case cause_kind::rounded_output: return "rounded-output";
    case cause_kind::float32_output: return "float32-output";
  }
  return "?";
}

const char* cause_title(cause_kind kind) {
  switch (kind) {
    case cause_kind::transposed_matrix: return "the transposed matrix (active and passive mixed up)";
    case cause_kind::conjugate_quaternion: return "the conjugate quaternion (active and passive, or Hamilton and JPL, mixed up)";
    case cause_kind::quaternion_xyzw: return "a quaternion in (x, y, z, w) order";
    case cause_kind::degrees_as_radians: return "degrees read as radians";
    case cause_kind::radians_as_degrees: return "radians read as degrees";
    case cause_kind::inverse_rotation: return "the inverse rotation (active and passive mixed up)";
    case cause_kind::reversed_order: return "the same axes in reversed order (intrinsic read as extrinsic)";
    case cause_kind::another_convention: return "another convention";
    case cause_kind::pole_snapped: return "angles snapped at a pole by a tolerance-based pole test";
    case cause_kind::free_angle_forced_to_zero: return "the third angle forced to 0 near, not at, the pole";
    case cause_kind::precision_lost_at_pole: return "precision lost next to the singularity";
    case cause_kind::reflection: return "a reflection (determinant -1)";
    case cause_kind::uniform_scale: return "a uniform scale";
    case cause_kind::quaternion_not_normalised: return "a quaternion not normalised";
    case cause_kind::axis_not_normalised: return "an axis not normalised";
    case cause_kind::rounded_output: return "rounded output";
    case cause_kind::float32_output: return "float32 output";
  }
  return "?";
}

const char* cause_measure_name(cause_kind kind) {
  switch (kind) {
    case cause_kind::pole_snapped:
    case cause_kind::free_angle_forced_to_zero:
    case cause_kind::precision_lost_at_pole: return "degrees from the pole";
    case cause_kind::uniform_scale: return "scale";
    case cause_kind::quaternion_not_normalised: return "|q|";
    case cause_kind::axis_not_normalised: return "|axis|";
    case cause_kind::rounded_output: return "digits (significant or decimal places, as each row says)";
    case cause_kind::float32_output: return "largest error";
    default: return "";
  }
}

}  // namespace rotproof::validate
