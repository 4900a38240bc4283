/// @file
/// Zero tests and exact counterexample search shared by the theorems.
#include "proof_support.hpp"

#include "rotproof/grid.hpp"
#include "rotproof/parallel.hpp"

#include <charconv>
#include <vector>

namespace rotproof {

bool vanishes_identically(const GiNaC::matrix& m, const angle_symbols& sym) {
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j)
      if (!reduce_trig(m(i, j), sym).is_zero()) return false;
  return true;
}

std::string describe_angles(const convention& conv, const std::array<int, 3>& degrees) {
  // Once per grid point and per orientation (20,000 times at step 15): appended in place, not
  // concatenated from temporaries.
  std::string out;
  out.reserve(conv.angle_names[0].size() + conv.angle_names[1].size() + conv.angle_names[2].size() + 32);
  for (std::size_t i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    out += conv.angle_names[i];
    out += " = ";
    char digits[16];
    out.append(digits, std::to_chars(digits, digits + sizeof digits, degrees[i]).ptr);
  }
  return out;
}

std::optional<std::string> find_nonzero_point(const GiNaC::matrix& residual, const symbolic_input& in,
                                              const std::string& what, const pinned_angle& pinned) {
  for (const int step : {90, 45, 30, 15}) {
    for (auto t : grid_triples(step)) {
      if (pinned) {
        if (t[pinned->first] != 0) continue;  // visit each point once, then move it to the pin
        t[pinned->first] = pinned->second;
      }
      const GiNaC::exmap values = angle_values(in.sym, t);
      for (unsigned i = 0; i < residual.rows(); ++i) {
        for (unsigned j = 0; j < residual.cols(); ++j) {
          const exact value = to_exact(residual(i, j).subs(values));
          if (value.is_zero()) continue;
          return describe_angles(in.conv, t) + ": entry (" + std::to_string(i) + ", " +
                 std::to_string(j) + ") of " + what + " is " + value.to_string() + ", not 0";
        }
      }
    }
  }
  return std::nullopt;
}

void refute_identity(certificate& c, const GiNaC::matrix& residual, const symbolic_input& in,
                     const std::string& what, const pinned_angle& pinned) {
  c.outcome = verdict::refuted;
  if (auto point = find_nonzero_point(residual, in, what, pinned)) {
    c.counterexample = *point;
  } else {
    c.counterexample = "no grid point shows it, but the normal form of " + what + " is " +
                       canonical_string(reduce_trig(residual, in.sym), in.sym) + ", not 0";
  }
}

void settle_identity(certificate& c, const GiNaC::matrix& residual, const symbolic_input& in, const std::string& what) {
  if (vanishes_identically(residual, in.sym)) {
    c.outcome = verdict::proven;
  } else {
    refute_identity(c, residual, in, what);
  }
}

void check_each(certificate& c, std::size_t n, std::size_t min_per_thread,
                const std::function<std::string(std::size_t)>& check,
                const std::function<proof_step(std::size_t, const std::string&)>& step,
                const std::function<std::string(std::size_t, const std::string&)>& counterexample) {
  std::vector<std::string> failures(n);
  c.steps.resize(c.steps.size() + n);
  const std::size_t first_step = c.steps.size() - n;
  parallel_for(n, min_per_thread, [&](std::size_t i) {
    failures[i] = check(i);
    c.steps[first_step + i] = step(i, failures[i]);
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (failures[i].empty()) continue;
    c.outcome = verdict::refuted;
    c.counterexample = counterexample(i, failures[i]);
    return;
  }
}

}  // namespace rotproof
