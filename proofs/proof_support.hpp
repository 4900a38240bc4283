/// @file
/// Shared pieces of the proofs: zero tests on symbolic matrices and exact counterexample search.
#pragma once

#include "theorem.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace rotproof {

/// True when every entry's trig normal form is 0, i.e. the matrix vanishes for all real angles.
bool vanishes_identically(const GiNaC::matrix& m, const angle_symbols& sym);

/// "heading = 90, attitude = 0, bank = 180" for the convention's angle names.
std::string describe_angles(const convention& conv, const std::array<int, 3>& degrees);

/// An exact point where the residual matrix is not zero, searched on the grids of step 90,
/// 45, 30 and 15 degrees in turn: "<angles>: entry (i, j) of <what> is <value>, not 0".
/// nullopt if every grid point gives 0 (the residual may still be non-zero elsewhere).
/// pinned = {angle index, degrees} searches only points with that angle at that value (for a
/// residual that was derived at that value).
using pinned_angle = std::optional<std::pair<int, int>>;
std::optional<std::string> find_nonzero_point(const GiNaC::matrix& residual, const symbolic_input& in,
                                              const std::string& what, const pinned_angle& pinned = {});

/// Refutes c with a witness: the grid point from find_nonzero_point, or, failing that, the
/// residual's non-zero normal form (which alone shows the identity fails somewhere).
void refute_identity(certificate& c, const GiNaC::matrix& residual, const symbolic_input& in,
                     const std::string& what, const pinned_angle& pinned = {});

/// The verdict on "residual = 0 for all angles": proven when it vanishes modulo c^2 + s^2 = 1,
/// refuted with refute_identity's witness otherwise.
void settle_identity(certificate& c, const GiNaC::matrix& residual, const symbolic_input& in, const std::string& what);

/// The gimbal-lock residual: R at the middle angle's pole (degrees) minus R(first + sign *
/// third, pole, 0), the angle sum expanded by the addition formulas.
GiNaC::matrix pole_residual(const symbolic_input& in, int pole_degrees, int sign);

/// The sign (+1 or -1) for which pole_residual vanishes identically, 0 when neither does.
int surviving_sign(const symbolic_input& in, int pole_degrees);

/// Checks items 0 .. n-1 on every core (check(i) is "" when item i passes, else why it fails;
/// it must not touch GiNaC objects): c.steps[i] = step(i, failure) in item order, and c is
/// refuted with counterexample(i, failure) for the first failing item.
void check_each(certificate& c, std::size_t n, std::size_t min_per_thread,
                const std::function<std::string(std::size_t)>& check,
                const std::function<proof_step(std::size_t, const std::string&)>& step,
                const std::function<std::string(std::size_t, const std::string&)>& counterexample);

}  // namespace rotproof
