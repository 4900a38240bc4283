/// @file
/// Maxima re-check script: the claim list and the script text built from it, so that the names
/// the script prints and the names maxima_claim_names returns can never drift apart.
#include "report/maxima_script.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace rotproof {
namespace {

// One restated claim: its name and a Maxima expression that evaluates to true when it holds.
struct claim {
  std::string name;
  std::string check;
};

std::string maxima_matrix(const exact_matrix& m) {
  std::string out = "matrix(";
  for (int i = 0; i < 3; ++i) {
    out += i > 0 ? ", [" : "[";
    for (int j = 0; j < 3; ++j) out += (j > 0 ? ", " : "") + m[i][j].to_string();
    out += "]";
  }
  return out + ")";
}

std::string maxima_list(const std::array<int, 3>& d) {
  return "[" + std::to_string(d[0]) + ", " + std::to_string(d[1]) + ", " + std::to_string(d[2]) + "]";
}

std::string maxima_list(const std::vector<exact>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i > 0 ? ", " : "") + values[i].to_string();
  return out + "]";
}

std::string elementary(axis a) {
  switch (a) {
    case axis::x: return "x";
    case axis::y: return "y";
    case axis::z: break;
  }
  return "z";
}

// Orientation index, zero-padded so that names sort in table order: "07".
std::string index_label(int index, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count).size());
  std::string s = std::to_string(index);
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

bool selected(const maxima_input& in, const std::string& theorem) {
  return in.theorems.empty() || std::find(in.theorems.begin(), in.theorems.end(), theorem) != in.theorems.end();
}

// The singular values of the middle angle: +-90 (Tait-Bryan) or 0 and 180 (proper Euler).
std::array<int, 2> poles(const convention& conv) {
  return conv.is_proper_euler() ? std::array<int, 2>{0, 180} : std::array<int, 2>{90, -90};
}

std::string pole_label(int degrees) { return (degrees > 0 ? "+" : "") + std::to_string(degrees); }

std::vector<claim> build_claims(const maxima_input& in) {
  if (in.step <= 0 || 360 % in.step != 0 || in.table.step != in.step || in.quarter_turns.step != 90) {
    throw std::invalid_argument("maxima_claim_names(): step " + std::to_string(in.step) +
                                " does not divide 360, or the tables are not of steps " + std::to_string(in.step) +
                                " and 90");
  }
  std::vector<claim> out;
  const auto add = [&](const std::string& theorem, const std::string& detail, const std::string& check) {
    if (selected(in, theorem)) out.push_back({detail.empty() ? theorem : theorem + "/" + detail, check});
  };
  add("closed-form", "", "rp_zero_matrix(rp_R - subst(rp_cs, rp_closed_form))");
  add("orthogonality", "", "rp_zero_matrix(transpose(rp_R) . rp_R - ident(3))");
  add("unit-determinant", "", "rp_zero(determinant(rp_R) - 1)");
  for (const maxima_grid_point& p : in.grid) {
    add("grid", std::to_string(p.degrees[0]) + "," + std::to_string(p.degrees[1]) + "," + std::to_string(p.degrees[2]),
        "rp_grid_claim(" + maxima_list(p.degrees) + ", " + maxima_matrix(p.matrix) + ")");
  }
  add("grid", "combinations", "rp_combinations_claim()");
  add("twenty-four", "quarter-turns", "rp_quarter_turns_claim()");
  add("twenty-four", "distinct", "rp_distinct_claim()");
  add("twenty-four", "cube-rotations", "rp_cube_rotations_claim()");
  add("singularities", "jacobian", "rp_zero(rp_gram_det - 8*rp_lock(rp_t2)^2)");
  add("singularities", "grid", "rp_singular_grid_claim()");
  const std::size_t n = in.table.orientations.size();
  for (const orientation& o : in.table.orientations) {
    add("singularities", index_label(o.index, n), "rp_singular_claim(" + std::to_string(o.index) + ")");
  }
  // At a pole of the middle angle only first + third or first - third matters (prove derives
  // which; either one rebuilding R is the claim).
  for (const int pole : poles(in.conv)) {
    const std::string at = "rp_rad(" + std::to_string(pole) + ")";
    add("gimbal-lock", pole_label(pole),
        "rp_zero_matrix(rp_rot(rp_t1, " + at + ", rp_t3) - rp_rot(rp_t1 + rp_t3, " + at + ", 0)) or " +
            "rp_zero_matrix(rp_rot(rp_t1, " + at + ", rp_t3) - rp_rot(rp_t1 - rp_t3, " + at + ", 0))");
  }
  for (const orientation& o : in.table.orientations) {
    const std::string label = index_label(o.index, n), i = std::to_string(o.index);
    add("encodings", label + "/angles", "rp_angles_claim(" + i + ")");
    add("encodings", label + "/quaternion", "rp_quaternion_claim(" + i + ")");
    add("encodings", label + "/axis-angle", "rp_axis_angle_claim(" + i + ")");
  }
  add("group", "closed", "rp_group_closed_claim()");
  add("group", "classes", "rp_group_classes_claim()");
  return out;
}

// Maxima's own definitions: elementary rotations and quaternions, the zero tests and one
// function per kind of claim. Nothing here comes from rotproof's arithmetic.
const char* const prelude = R"(display2d: false$
ratprint: false$
rp_passed: 0$
rp_failed: 0$
/* r is what errcatch returned: [true] when the check ran and held; [] after a Maxima error. */
rp_claim(name, r) := if r = [true]
  then (rp_passed: rp_passed + 1, printf(true, "PASS ~a~%", name))
  else (rp_failed: rp_failed + 1, printf(true, "FAIL ~a~%", name))$
/* Sound zero test: each method only rewrites e into an equal expression, so an identity that
   none of them reduces to 0 is a FAIL, never a PASS. */
rp_zero(e) := is(ratsimp(e) = 0) or is(radcan(e) = 0)
  or is(ratsimp(trigsimp(trigexpand(e))) = 0) or is(ratsimp(trigreduce(expand(e))) = 0)$
rp_zero_list(l) := every(rp_zero, l)$
/* a = b for real algebraic numbers: their difference vanishes, or (when Maxima cannot denest
   the radicals, as with sqrt(2 + sqrt(2))) their squares agree and their signs do. */
rp_same(a, b) := rp_zero(a - b) or (rp_zero(a^2 - b^2) and is(float(a)*float(b) >= 0))$
rp_zero_matrix(m) := rp_zero_list(flatten(args(m)))$
rp_rad(d) := d*%pi/180$
/* Exact cosine and sine of d degrees. Maxima evaluates multiples of 30 and 45 degrees itself; a
   multiple 15 k is written as 45 k - 30 k and expanded, since it leaves cos(%pi/12) alone; a
   multiple of 7.5 (a half angle) by the half-angle formulas, the sign taken from a float (such
   a value is never near 0: the zeros lie at multiples of 90). */
rp_cosd(d) := if integerp(d/15) then subst([rp_x45 = (d/15)*%pi/4, rp_x30 = -(d/15)*%pi/6], trigexpand(cos(rp_x45 + rp_x30)))
  elseif integerp(2*d/15) then (if float(cos(rp_rad(d))) < 0 then -1 else 1)*sqrt((1 + rp_cosd(2*d))/2)
  else cos(rp_rad(d))$
rp_sind(d) := if integerp(d/15) then subst([rp_x45 = (d/15)*%pi/4, rp_x30 = -(d/15)*%pi/6], trigexpand(sin(rp_x45 + rp_x30)))
  elseif integerp(2*d/15) then (if float(sin(rp_rad(d))) < 0 then -1 else 1)*sqrt((1 - rp_cosd(2*d))/2)
  else sin(rp_rad(d))$
/* Active, right-handed rotations about the coordinate axes and their half-angle quaternions
   (w, x, y, z). */
rp_rx(t) := matrix([1, 0, 0], [0, cos(t), -sin(t)], [0, sin(t), cos(t)])$
rp_ry(t) := matrix([cos(t), 0, sin(t)], [0, 1, 0], [-sin(t), 0, cos(t)])$
rp_rz(t) := matrix([cos(t), -sin(t), 0], [sin(t), cos(t), 0], [0, 0, 1])$
rp_qx(t) := [cos(t/2), sin(t/2), 0, 0]$
rp_qy(t) := [cos(t/2), 0, sin(t/2), 0]$
rp_qz(t) := [cos(t/2), 0, 0, sin(t/2)]$
/* Hamilton product. */
rp_qmul(a, b) := [a[1]*b[1] - a[2]*b[2] - a[3]*b[3] - a[4]*b[4],
                  a[1]*b[2] + a[2]*b[1] + a[3]*b[4] - a[4]*b[3],
                  a[1]*b[3] - a[2]*b[4] + a[3]*b[1] + a[4]*b[2],
                  a[1]*b[4] + a[2]*b[3] - a[3]*b[2] + a[4]*b[1]]$
/* The rotation matrix of a unit quaternion. */
rp_qmatrix(q) := block([w: q[1], x: q[2], y: q[3], z: q[4]], matrix(
  [1 - 2*(y^2 + z^2), 2*(x*y - z*w), 2*(x*z + y*w)],
  [2*(x*y + z*w), 1 - 2*(x^2 + z^2), 2*(y*z - x*w)],
  [2*(x*z - y*w), 2*(y*z + x*w), 1 - 2*(x^2 + y^2)]))$
/* Rodrigues: R = I + sin(t) K + (1 - cos(t)) K^2, K the cross-product matrix of the axis,
   given cos(t) for t in [0, 180] (so sin(t) = sqrt(1 - cos(t)^2)). */
rp_rodrigues(n, c) := block([k: matrix([0, -n[3], n[2]], [n[3], 0, -n[1]], [-n[2], n[1], 0])],
  ident(3) + sqrt(1 - c^2)*k + (1 - c)*(k . k))$
rp_first_nonzero_positive(l) := block([nz: sublist(l, lambda([e], not rp_zero(e)))],
  is(nz # []) and is(first(nz) > 0))$
)";

// Claim checks, after the convention and the data are defined.
const char* const checks = R"(rp_R: rp_rot(rp_t1, rp_t2, rp_t3)$
rp_Q: rp_qrot(rp_t1, rp_t2, rp_t3)$
/* The exact values of cos and sin of the angles (and of their halves) at d degrees. */
rp_trig_at(d) := [cos(rp_t1) = rp_cosd(d[1]), sin(rp_t1) = rp_sind(d[1]), cos(rp_t2) = rp_cosd(d[2]),
  sin(rp_t2) = rp_sind(d[2]), cos(rp_t3) = rp_cosd(d[3]), sin(rp_t3) = rp_sind(d[3])]$
rp_half_trig_at(d) := [cos(rp_t1/2) = rp_cosd(d[1]/2), sin(rp_t1/2) = rp_sind(d[1]/2),
  cos(rp_t2/2) = rp_cosd(d[2]/2), sin(rp_t2/2) = rp_sind(d[2]/2),
  cos(rp_t3/2) = rp_cosd(d[3]/2), sin(rp_t3/2) = rp_sind(d[3]/2)]$
rp_at(d) := subst(rp_trig_at(d), rp_R)$
rp_qat(d) := subst(rp_half_trig_at(d), rp_Q)$
rp_cs: [rp_c1 = cos(rp_t1), rp_s1 = sin(rp_t1), rp_c2 = cos(rp_t2), rp_s2 = sin(rp_t2),
        rp_c3 = cos(rp_t3), rp_s3 = sin(rp_t3)]$
/* Jacobian of the nine entries by the three angles: rank < 3 exactly where det(J^T J) = 0. */
rp_entries: flatten(args(rp_R))$
rp_J: apply(matrix, makelist(makelist(diff(rp_entries[i], [rp_t1, rp_t2, rp_t3][k]), k, 1, 3), i, 1, 9))$
rp_G: transpose(rp_J) . rp_J$
rp_gram_det: determinant(rp_G)$
rp_gram_at(d) := determinant(subst(rp_trig_at(d), rp_G))$
rp_grid_of(st) := block([v: makelist(k*st, k, 0, 360/st - 1)], create_list([a, b, c], a, v, b, v, c, v))$
rp_triples: rp_grid_of(rp_step)$
rp_indices: makelist(i, i, 1, rp_count)$
rp_qt_indices: makelist(i, i, 1, rp_qt_count)$
rp_distinct_count(ms) := length(unique(map(lambda([m], args(ratsimp(m))), ms)))$
/* grid: the angles give this exact matrix (integer on the quarter-turn grid), orthogonal with
   determinant 1 ... */
rp_grid_claim(d, m) := rp_zero_matrix(rp_at(d) - m)
  and (is(rp_step # 90) or every(integerp, flatten(args(m))))
  and rp_zero_matrix(transpose(m) . m - ident(3)) and rp_zero(determinant(m) - 1)$
/* ... and the combinations the table lists are the whole grid, each once, each reaching its
   orientation's matrix. */
rp_combinations_claim() := is(sort(lreduce(append, map(lambda([i], rp_combos[i]), rp_indices), [])) = sort(rp_triples))
  and every(lambda([i], every(lambda([d], rp_zero_matrix(rp_at(d) - rp_matrix[i])), rp_combos[i])), rp_indices)$
/* twenty-four: the 64 quarter-turn combinations give 24 distinct matrices, each a signed
   permutation matrix of determinant +1 (there are exactly 24); the tabulated quarter turns
   are 24 pairwise different such matrices. */
rp_one_nonzero(l) := is(length(sublist(l, lambda([e], is(e # 0)))) = 1)$
rp_signed_permutation(m) := every(lambda([e], member(e, [-1, 0, 1])), flatten(args(m)))
  and every(rp_one_nonzero, args(m)) and every(rp_one_nonzero, args(transpose(m)))
  and is(determinant(m) = 1)$
rp_quarter_turns_claim() := block([ms: map(rp_at, rp_grid_of(90))],
  is(length(ms) = 64) and is(rp_distinct_count(ms) = 24) and every(rp_signed_permutation, ms))$
rp_distinct_claim() := block([ok: is(rp_qt_count = 24)],
  for i thru rp_qt_count do for j from i + 1 thru rp_qt_count do
    if rp_zero_matrix(rp_qt_matrix[i] - rp_qt_matrix[j]) then ok: false,
  ok)$
rp_cube_rotations_claim() := every(lambda([i], rp_signed_permutation(rp_qt_matrix[i])), rp_qt_indices)$
/* singularities: of the n^3 grid points (n = 360/step) k n^2 make J lose rank, reaching k n
   distinct matrices, k the number of poles on the grid; an orientation is flagged singular exactly where J loses rank at its
   angles. */
rp_singular_grid_claim() := block([s: sublist(rp_triples, lambda([d], rp_zero(rp_gram_at(d)))), n: 360/rp_step,
    k: length(sublist(rp_poles, lambda([p], is(mod(p, rp_step) = 0))))],
  is(length(s) = k*n^2) and is(rp_distinct_count(map(rp_at, s)) = k*n))$
rp_singular_claim(i) := is(rp_singular[i] = rp_zero(rp_gram_at(rp_angles[i])))$
/* encodings: canonical ranges (first and third in (-180, 180], middle in rp_middle, third 0
   at a pole), and the angles rebuild the matrix ... */
rp_canonical_angles(d) := is(-180 < d[1]) and is(d[1] <= 180) and is(rp_middle[1] <= d[2]) and is(d[2] <= rp_middle[2])
  and is(-180 < d[3]) and is(d[3] <= 180) and (not member(d[2], rp_poles) or is(d[3] = 0))$
rp_angles_claim(i) := rp_canonical_angles(rp_angles[i]) and rp_zero_matrix(rp_at(rp_angles[i]) - rp_matrix[i])$
/* ... the quaternion is a unit, canonical in sign, rebuilds the matrix and is +-the product of
   the elementary half-angle quaternions ... */
rp_quaternion_claim(i) := block([q: rp_q[i], p: rp_qat(rp_angles[i])],
  rp_zero(apply("+", q^2) - 1) and rp_first_nonzero_positive(q)
  and rp_zero_matrix(rp_qmatrix(q) - rp_matrix[i]) and (every(rp_same, q, p) or every(rp_same, q, -p)))$
/* ... and the axis-angle pair (unit axis, angle in [0, 180] given by its cosine and, when a
   multiple of 15, in degrees; axis (1, 0, 0) at 0, first non-zero axis component positive at
   180) rebuilds it by Rodrigues' formula. */
rp_axis_angle_claim(i) := block([n: rp_axis[i], t: rp_angle[i], c: rp_cos_angle[i]],
  rp_zero(apply("+", n^2) - 1) and is(-1 <= c) and is(c <= 1)
  and (not integerp(t) or (is(0 <= t) and is(t <= 180) and rp_zero(rp_cosd(t) - c)))
  and (if c = 1 then is(n = [1, 0, 0]) elseif c = -1 then rp_first_nonzero_positive(n) else true)
  and rp_zero_matrix(rp_rodrigues(n, c) - rp_matrix[i]))$
/* group: the quarter turns contain the identity, every product and every inverse ... */
rp_qt_find(m) := sublist(rp_qt_indices, lambda([k], is(m = rp_qt_matrix[k])))$
rp_group_closed_claim() := is(rp_qt_find(ident(3)) # [])
  and every(lambda([i], every(lambda([j], is(length(rp_qt_find(rp_qt_matrix[i] . rp_qt_matrix[j])) = 1)),
                              rp_qt_indices)), rp_qt_indices)
  and every(lambda([i], is(length(rp_qt_find(transpose(rp_qt_matrix[i]))) = 1)), rp_qt_indices)$
/* ... and their conjugacy classes are the identity, 3 face half-turns, 6 face quarter-turns,
   6 edge half-turns and 8 vertex third-turns. A rotation's kind: [trace, non-zero diagonal
   entries] (identity [3, 3], face half [-1, 3], face quarter [1, 1], edge half [-1, 1],
   vertex third [0, 0]). */
rp_kind(m) := [m[1, 1] + m[2, 2] + m[3, 3], length(sublist([m[1, 1], m[2, 2], m[3, 3]], lambda([e], is(e # 0))))]$
rp_class(i) := sort(unique(map(lambda([g], first(rp_qt_find(rp_qt_matrix[g] . rp_qt_matrix[i] . transpose(rp_qt_matrix[g])))),
                               rp_qt_indices)))$
rp_group_classes_claim() := block([classes: unique(map(rp_class, rp_qt_indices))],
  every(lambda([c], is(length(unique(map(lambda([k], rp_kind(rp_qt_matrix[k])), c))) = 1)), classes)
  and is(sort(map(lambda([c], [length(c), rp_kind(rp_qt_matrix[first(c)])]), classes))
         = sort([[1, [3, 3]], [3, [-1, 3]], [6, [1, 1]], [6, [-1, 1]], [8, [0, 0]]])))$
)";

}  // namespace

std::vector<std::string> maxima_claim_names(const maxima_input& in) {
  std::vector<std::string> names;
  for (const claim& c : build_claims(in)) names.push_back(c.name);
  return names;
}

std::string maxima_script(const maxima_input& in) {
  const std::vector<claim> claims = build_claims(in);
  const convention& conv = in.conv;
  std::string out;
  out += "/* rotproof: an independent re-check in Maxima of what `rotproof prove` certifies for " + conv.name +
         " (" + conv.frame_string() + " " + conv.sequence_string() + ", R = " + conv.product_string() + ").\n";
  out += "   Run: maxima -q -r 'batchload(\"FILE\")$' </dev/null\n";
  out += "   Prints PASS or FAIL and the claim's name, one line per claim (" + std::to_string(claims.size()) +
         "), then a summary line. */\n";
  out += prelude;

  // The convention: angles 1, 2, 3 in application order; intrinsic rotations compose on the
  // right (about the rotated axes), extrinsic ones on the left (about the fixed axes).
  std::array<std::string, 3> r, q;
  for (int i = 0; i < 3; ++i) {
    const std::string a = "rp_a" + std::to_string(i + 1);
    r[i] = "rp_r" + elementary(conv.sequence[i]) + "(" + a + ")";
    q[i] = "rp_q" + elementary(conv.sequence[i]) + "(" + a + ")";
  }
  if (conv.kind == frame::extrinsic) {
    std::swap(r[0], r[2]);
    std::swap(q[0], q[2]);
  }
  out += "/* " + conv.frame_string() + " " + conv.sequence_string() + (conv.passive ? ", passive" : "") +
         ": R = " + conv.product_string() + " */\n";
  const std::string product = r[0] + " . " + r[1] + " . " + r[2];
  const std::string q_product = "rp_qmul(rp_qmul(" + q[0] + ", " + q[1] + "), " + q[2] + ")";
  // A passive convention rotates the frame: the transposed matrix, the conjugate quaternion.
  out += "rp_rot(rp_a1, rp_a2, rp_a3) := " + (conv.passive ? "transpose(" + product + ")" : product) + "$\n";
  out += "rp_qrot(rp_a1, rp_a2, rp_a3) := " +
         (conv.passive ? "block([p: " + q_product + "], [p[1], -p[2], -p[3], -p[4]])" : q_product) + "$\n";
  const std::array<int, 2> pole = poles(conv);
  const bool proper = conv.is_proper_euler();
  out += "/* Singular where " + std::string(proper ? "sin" : "cos") + "(middle angle) = 0; canonical middle angle in " +
         (proper ? "[0, 180]" : "[-90, 90]") + ". */\n";
  out += std::string("rp_lock(t) := ") + (proper ? "sin(t)" : "cos(t)") + "$\n";
  out += std::string("rp_middle: ") + (proper ? "[0, 180]" : "[-90, 90]") + "$\n";
  out += "rp_poles: [" + std::to_string(pole[0]) + ", " + std::to_string(pole[1]) + "]$\n";

  // The data prove certifies, as rotproof computed it.
  out += "/* The stated closed form, in rp_c1 = cos(angle 1), rp_s1 = sin(angle 1), ... */\n";
  out += "rp_closed_form: matrix(";
  for (int i = 0; i < 3; ++i) {
    out += i > 0 ? ",\n  [" : "\n  [";
    for (int j = 0; j < 3; ++j) out += (j > 0 ? ", " : "") + in.closed_form[i][j];
    out += "]";
  }
  out += ")$\n";
  out += "rp_step: " + std::to_string(in.step) + "$\n";
  out += "/* The table: index, canonical angles, matrix, quaternion (w, x, y, z), axis, angle in\n"
         "   degrees (unknown off the 15-degree lattice), its cosine, singular, the grid combinations\n"
         "   that reach it. */\n";
  out += "rp_orientation(i, angles, m, q, n, t, c, singular, combos) := (rp_angles[i]: angles, rp_matrix[i]: m,\n"
         "  rp_q[i]: q, rp_axis[i]: n, rp_angle[i]: t, rp_cos_angle[i]: c, rp_singular[i]: singular,\n"
         "  rp_combos[i]: combos)$\n";
  for (const orientation& o : in.table.orientations) {
    std::string combos = "[";
    for (std::size_t k = 0; k < o.combinations.size(); ++k) combos += (k > 0 ? ", " : "") + maxima_list(o.combinations[k]);
    combos += "]";
    out += "rp_orientation(" + std::to_string(o.index) + ", " + maxima_list(o.angles) + ", " + maxima_matrix(o.matrix) +
           ",\n  " + maxima_list(std::vector<exact>{o.q.w, o.q.x, o.q.y, o.q.z}) + ", " +
           "[" + axis_component(o.rotation, 0) + ", " + axis_component(o.rotation, 1) + ", " +
           axis_component(o.rotation, 2) + "], " +
           (o.rotation.angle_known ? std::to_string(o.rotation.angle_degrees) : std::string("unknown")) + ", " +
           o.rotation.cos_angle.to_string() + ", " + (o.singular ? "true" : "false") + ",\n  " + combos + ")$\n";
  }
  out += "rp_count: " + std::to_string(in.table.orientations.size()) + "$\n";
  out += "/* The quarter-turn table's matrices (the twenty-four and group theorems). */\n";
  for (const orientation& o : in.quarter_turns.orientations)
    out += "rp_qt_matrix[" + std::to_string(o.index) + "]: " + maxima_matrix(o.matrix) + "$\n";
  out += "rp_qt_count: " + std::to_string(in.quarter_turns.orientations.size()) + "$\n";
  out += checks;

  out += "/* The claims. */\n";
  for (const claim& c : claims) out += "rp_claim(\"" + c.name + "\", errcatch(" + c.check + "))$\n";
  out += "printf(true, \"rotproof-maxima: ~d claims, ~d passed, ~d failed~%\", rp_passed + rp_failed, rp_passed, "
         "rp_failed)$\n";
  return out;
}

}  // namespace rotproof
