/// @file
/// Grid and random test vectors with correctly rounded expected values.
#include "validate/vectors.hpp"

#include "rotproof/grid.hpp"
#include "validate/fast_rotation.hpp"
#include "validate/precise.hpp"
#include "validate/stress_vectors.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace rotproof::validate {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// A double in [0, 1) from 53 random bits: the same on every platform (std distributions are not).
double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1p-53; }

std::string num(double x) { return fmt::format("{:.17g}", x); }

void canonical_sign(quat& q) {
  for (double c : q) {
    if (c == 0) continue;
    if (c < 0)
      for (double& d : q) d = -d;
    return;
  }
}

// The canonical axis-angle of a quaternion with its canonical sign (w >= 0): the angle in
// degrees in [0, 180] as 2 atan2(|v|, w); axis (1, 0, 0) at 0; at 180 (w = 0) the canonical
// sign already makes the first non-zero axis component positive.
std::array<double, 4> axis_angle_of(const quat& q) {
  const double v = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (v == 0) return {1, 0, 0, 0};
  return {q[1] / v, q[2] / v, q[3] / v, 2 * std::atan2(v, q[0]) / degrees_to_radians};
}

}  // namespace

std::array<double, 3> random_angles(std::uint64_t seed, long index, bool proper_euler) {
  std::array<double, 3> a{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double u = unit_interval(splitmix64(seed * 0x100000001B3ULL + static_cast<std::uint64_t>(index) * 3 + i));
    if (i == 1) a[i] = proper_euler ? 180 * u : -90 + 180 * u;
    else a[i] = -180 + 360 * u;
  }
  return a;
}

std::vector<test_vector> vector_set(const vectors_request& request) {
  const convention& conv = request.conv;
  std::vector<test_vector> out;
  const auto add = [&](std::string_view family, const std::array<double, 3>& angles, const mat3& m, quat q,
                       const lattice_entry* exact) {
    canonical_sign(q);
    test_vector v;
    v.family = std::string(family);
    v.angles = angles;
    v.matrix = m;
    v.quaternion = q;
    v.axis_angle = axis_angle_of(q);
    if (exact != nullptr) {
      bool negated = false;
      for (std::size_t i = 0; i < 4; ++i)
        if (q[i] != exact->q[i]) negated = true;
      v.exact = true;
      v.matrix_exact = exact->m_exact;
      for (std::size_t i = 0; i < 4; ++i) v.quaternion_exact[i] = negated ? exact->q_negated[i] : exact->q_exact[i];
    }
    out.push_back(std::move(v));
  };
  const lattice_cache cache(conv);
  for (const std::array<int, 3>& t : grid_triples(request.step)) {
    const lattice_entry& e = cache.get(t);
    add("grid", {static_cast<double>(t[0]), static_cast<double>(t[1]), static_cast<double>(t[2])}, e.m, e.q, &e);
  }
  for (long i = 0; i < request.random; ++i) {
    const std::array<double, 3> a = random_angles(request.seed, i, conv.is_proper_euler());
    mat3 m{};
    quat q{};
    correctly_rounded_reference(conv, true, a, m, q);
    add("random", a, m, q, nullptr);
  }
  if (!request.stress) return out;
  for (const stress_case& c : stress_cases(conv)) {
    std::array<int, 3> lattice{};
    if (on_lattice(c.degrees, lattice)) {
      const lattice_entry& e = cache.get(lattice);
      add(c.family, c.degrees, e.m, e.q, &e);
      continue;
    }
    mat3 m{};
    quat q{};
    correctly_rounded_reference(conv, true, c.degrees, m, q);
    add(c.family, c.degrees, m, q, nullptr);
  }
  return out;
}

std::string make_vectors(const vectors_request& request) {
  const auto& names = request.conv.angle_names;
  std::string out;
  if (!request.jsonl) {
    if (request.stress) out += "family,";
    out += names[0] + "," + names[1] + "," + names[2];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out += fmt::format(",m{}{}", r, c);
    out += request.stress ? ",qw,qx,qy,qz,axis_x,axis_y,axis_z,angle\n" : ",qw,qx,qy,qz\n";
  }
  for (const test_vector& v : vector_set(request)) {
    if (!request.jsonl) {
      if (request.stress) out += v.family + ",";
      out += num(v.angles[0]) + "," + num(v.angles[1]) + "," + num(v.angles[2]);
      for (double x : v.matrix) out += "," + num(x);
      for (double x : v.quaternion) out += "," + num(x);
      if (request.stress)
        for (double x : v.axis_angle) out += "," + num(x);
      out += "\n";
      continue;
    }
    static const char* const qn[4] = {"qw", "qx", "qy", "qz"};
    out += request.stress ? fmt::format("{{\"family\": \"{}\", ", v.family) : "{";
    out += fmt::format("\"{}\": {}, \"{}\": {}, \"{}\": {}", names[0], num(v.angles[0]), names[1], num(v.angles[1]),
                       names[2], num(v.angles[2]));
    for (std::size_t i = 0; i < 9; ++i) out += fmt::format(", \"m{}{}\": {}", i / 3, i % 3, num(v.matrix[i]));
    for (std::size_t i = 0; i < 4; ++i) out += fmt::format(", \"{}\": {}", qn[i], num(v.quaternion[i]));
    if (request.stress) {
      static const char* const an[4] = {"axis_x", "axis_y", "axis_z", "angle"};
      for (std::size_t i = 0; i < 4; ++i) out += fmt::format(", \"{}\": {}", an[i], num(v.axis_angle[i]));
    }
    if (v.exact) {
      out += ", \"exact\": {";
      for (std::size_t i = 0; i < 9; ++i) out += fmt::format("{}\"m{}{}\": \"{}\"", i ? ", " : "", i / 3, i % 3, v.matrix_exact[i]);
      for (std::size_t i = 0; i < 4; ++i) out += fmt::format(", \"{}\": \"{}\"", qn[i], v.quaternion_exact[i]);
      out += "}";
    }
    out += "}\n";
  }
  return out;
}

}  // namespace rotproof::validate
