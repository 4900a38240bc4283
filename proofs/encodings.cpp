/// @file
/// Theorem encodings: for each tabulated orientation the half-angle quaternion, the axis-angle
/// pair and the canonical angles all rebuild exactly the tabulated matrix.
#include "proof_support.hpp"

#include "rotproof/euler.hpp"
#include "rotproof/exact_size_text.hpp"
#include "rotproof/grid.hpp"
#include "rotproof/polynomial_matrix.hpp"

namespace rotproof {
namespace {

// Baker's half-angle formula for heading-attitude-bank, written out as stated (1 = heading,
// 2 = attitude, 3 = bank), independently of the quaternion products in the core.
quaternion half_angle_quaternion(const std::array<int, 3>& angles) {
  const exact c1 = cos_half_degrees(angles[0]), s1 = sin_half_degrees(angles[0]);
  const exact c2 = cos_half_degrees(angles[1]), s2 = sin_half_degrees(angles[1]);
  const exact c3 = cos_half_degrees(angles[2]), s3 = sin_half_degrees(angles[2]);
  return quaternion{c1 * c2 * c3 - s1 * s2 * s3, s1 * s2 * c3 + c1 * c2 * s3, s1 * c2 * c3 + c1 * s2 * s3,
                    c1 * s2 * c3 - s1 * c2 * s3};
}

// The certificate prints all of these for every orientation (6,384 at step 15): appended in
// place rather than concatenated.
void append_quaternion(std::string& out, const quaternion& q) {
  out += '(';
  q.w.append_to(out);
  for (const exact* c : {&q.x, &q.y, &q.z}) {
    out += ", ";
    c->append_to(out);
  }
  out += ')';
}

void append_axis(std::string& out, const axis_angle& aa) {
  out += '(';
  for (int i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    append_axis_component(out, aa, i);
  }
  out += ')';
}

void append_angle(std::string& out, const axis_angle& aa) {
  if (aa.angle_known) {
    out += std::to_string(aa.angle_degrees);
    return;
  }
  out += "acos(";
  aa.cos_angle.append_to(out);
  out += ')';
}

std::string quaternion_string(const quaternion& q) {
  std::string out;
  append_quaternion(out, q);
  return out;
}

std::string axis_string(const axis_angle& aa) {
  std::string out;
  append_axis(out, aa);
  return out;
}

std::string angle_string(const axis_angle& aa) {
  std::string out;
  append_angle(out, aa);
  return out;
}

// The symbolic matrix at these angles when it is not m, else nullopt: read from the evaluated
// grid when they lie on it (the grid is that substitution, made once for all triples; compared
// in place, not copied), else substituted here.
std::optional<exact_matrix> other_than(const exact_matrix& m, const std::array<int, 3>& angles,
                                       const grid_classes& grid, const polynomial_matrix& rotation) {
  if (const std::optional<std::size_t> index = grid.index_of(angles)) {
    const exact_matrix& on_grid = grid.points()[*index].matrix;
    if (on_grid == m) return std::nullopt;
    return on_grid;
  }
  exact_matrix rebuilt = rotation.at(angles);
  if (rebuilt == m) return std::nullopt;
  return rebuilt;
}

// The first failed check for one orientation, or "".
std::string check_orientation(const orientation& o, const proof_input& in, const polynomial_matrix& rotation,
                              const grid_classes& grid) {
  const exact_matrix& m = o.matrix;
  if (!in_canonical_ranges(in.conv, o.angles)) return "angles " + describe_angles(in.conv, o.angles) + " are not canonical";
  // The sign rule checked as stated (first non-zero of w, x, y, z positive), not through
  // canonical_sign(), which made the quaternion.
  for (const exact* component : {&o.q.w, &o.q.x, &o.q.y, &o.q.z}) {
    if (component->is_zero()) continue;
    if (component->sign() < 0) return "quaternion " + quaternion_string(o.q) + " does not have the canonical sign";
    break;
  }
  // Baker's written-out formula applies to active heading-attitude-bank; for the others the
  // quaternion is judged by the matrix it rebuilds (below).
  const bool baker = is_heading_attitude_bank_sequence(in.conv) && !in.conv.passive;
  const quaternion formula = baker ? canonical_sign(half_angle_quaternion(o.angles)) : o.q;
  if (!(o.q == formula)) {
    return "quaternion " + quaternion_string(o.q) + " differs from the half-angle formula " + quaternion_string(formula);
  }
  // On machine words for every lattice quaternion; exact arithmetic decides the rest and
  // spells out every failure.
  if (unit_and_rebuilds_on_words(o.q, m) != true) {
    const exact norm = o.q.w * o.q.w + o.q.x * o.q.x + o.q.y * o.q.y + o.q.z * o.q.z;
    if (norm != exact(1)) return "quaternion " + quaternion_string(o.q) + " has norm^2 " + norm.to_string();
    if (to_matrix(o.q) != m) {
      return "quaternion " + quaternion_string(o.q) + " gives " + to_string(to_matrix(o.q)) + ", not " + to_string(m);
    }
  }
  const axis_angle& aa = o.rotation;
  // Off the lattice on machine words (the axis' large denominators met once); exact
  // arithmetic decides every other case and spells out every failure.
  const bool axis_on_words = unit_and_rebuilds_on_words(aa, m) == true;
  const exact_vector& n = aa.axis;
  if (!axis_on_words) {
    const exact length = aa.root * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length != exact(1)) return "axis " + axis_string(aa) + " has length^2 " + length.to_string();
  }
  if (aa.angle_known && (aa.angle_degrees < 0 || aa.angle_degrees > 180 || cos_degrees(aa.angle_degrees) != aa.cos_angle))
    return "axis-angle angle " + std::to_string(aa.angle_degrees) + " is outside [0, 180] or disagrees with its cosine";
  if (!axis_on_words && to_matrix(aa) != m) {
    return "axis-angle " + axis_string(aa) + ", " + angle_string(aa) + " gives " + to_string(to_matrix(aa)) + ", not " +
           to_string(m);
  }
  if (const std::optional<exact_matrix> rebuilt = other_than(m, o.angles, grid, rotation)) {
    return "angles " + describe_angles(in.conv, o.angles) + " give " + to_string(*rebuilt) + ", not " + to_string(m);
  }
  return "";
}

}  // namespace

certificate prove_encodings(const proof_input& in) {
  certificate c;
  c.name = "encodings";
  const bool baker = is_heading_attitude_bank_sequence(in.conv) && !in.conv.passive;
  c.statement = "for each of the " + std::to_string(in.table.orientations.size()) + " orientations the half-angle quaternion" +
                (baker ? std::string(" (w = c1c2c3 - s1s2s3, x = s1s2c3 + c1c2s3, y = s1c2c3 + c1s2s3, z = c1s2c3 - s1c2s3)")
                       : std::string(" (the product of the elementary half-angle quaternions)")) +
                " and the axis-angle pair rebuild exactly its matrix, and so do its canonical angles, which lie "
                "in the canonical ranges";
  c.method = "exact arithmetic: quaternion -> matrix, Rodrigues' formula for axis-angle, and "
             "substitution of the canonical angles into the symbolic matrix";
  c.outcome = verdict::proven;
  const polynomial_matrix rotation(in.rotation, in.sym);
  const std::shared_ptr<const grid_classes> grouped = shared_classes(in.rotation, in.sym, in.table.step);
  const std::vector<std::string>& printed = grouped->printed();
  // The grid theorem printed each distinct matrix already, and an orientation that passed its
  // checks has its angles' grid matrix (check_orientation compared them), whose class is
  // printed the same: called for passed orientations only, it reuses that text unread.
  const auto append_matrix = [&](std::string& out, const orientation& o) {
    if (const std::optional<std::size_t> index = grouped->index_of(o.angles)) {
      out += printed[grouped->class_of(*index)];
      return;
    }
    append_to(out, o.matrix);
  };
  const std::vector<orientation>& all = in.table.orientations;
  check_each(
      c, all.size(), 64, [&](std::size_t i) { return check_orientation(all[i], in, rotation, *grouped); },
      [&](std::size_t i, const std::string& failure) {
        const orientation& o = all[i];
        // Steps run from about 300 to over 1,000 bytes: built to their exact size.
        std::string result = exact_size_text([&](std::string& out) {
          out += "q = ";
          append_quaternion(out, o.q);
          out += ", axis ";
          append_axis(out, o.rotation);
          out += " angle ";
          append_angle(out, o.rotation);
          out += ": ";
          if (failure.empty()) {
            out += "all rebuild ";
            append_matrix(out, o);
          } else {
            out += failure;
          }
        });
        return proof_step{"#" + std::to_string(o.index) + " " + describe_angles(in.conv, o.angles), std::move(result)};
      },
      [&](std::size_t i, const std::string& failure) { return "orientation " + std::to_string(all[i].index) + ": " + failure; });
  if (in.table.orientations.empty()) {
    c.outcome = verdict::refuted;
    c.counterexample = "the table has no orientations";
  }
  return c;
}

}  // namespace rotproof
