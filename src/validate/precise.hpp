/// @file
/// Where rotproof's own rounding could decide a verdict, it does not: exact reference values
/// on the 15-degree lattice, and a recheck of a row in CLN at rising precision.
#pragma once

#include "validate/checks.hpp"
#include "validate/checks_impl.hpp"
#include "validate/fast_rotation.hpp"

#include <array>
#include <memory>
#include <mutex>
#include <string>

namespace rotproof::validate {

/// CLN is not thread-safe (reference counts, caches, the default float format): every use of
/// it in validate holds this lock, and no CLN object outlives the locked scope.
std::mutex& cln_mutex();

/// The exact matrix and quaternion of an angle triple on the 15-degree lattice.
struct lattice_entry {
  mat3 m{};                             ///< nearest doubles (correctly rounded)
  quat q{};
  std::array<std::string, 9> m_exact;   ///< canonical strings, "sqrt(2)/2"
  std::array<std::string, 4> q_exact;
  std::array<std::string, 4> q_negated;  ///< of -q
};

/// Exact references by triple, computed once each. Thread-safe.
class lattice_cache {
 public:
  explicit lattice_cache(const convention& conv);
  ~lattice_cache();
  lattice_cache(const lattice_cache&) = delete;
  lattice_cache& operator=(const lattice_cache&) = delete;
  /// Precondition: each angle a multiple of 15 degrees with |angle| <= 10^7.
  const lattice_entry& get(const std::array<int, 3>& degrees) const;

 private:
  friend struct precise_access;
  struct impl;
  std::unique_ptr<impl> impl_;
};

/// The matrix and quaternion of three angles (degrees or radians) for a convention,
/// computed in CLN at 40 digits and rounded to the nearest doubles. Thread-safe.
void correctly_rounded_reference(const convention& conv, bool degrees, const std::array<double, 3>& angles, mat3& m,
                                 quat& q);

/// True when the three values are multiples of 15 degrees (and small enough for int).
bool on_lattice(const std::array<double, 3>& degrees, std::array<int, 3>& out);

/// Recomputes every check of a row in CLN (inputs read as the exact rationals of their
/// doubles; lattice references exact, others at 40, 80, ... 640 digits) and decides each
/// against its allowed error. values gets the precise values rounded to double; pass[i] the verdict
/// of values.items[i]. lattice: the row's triple when on the lattice, else nullptr.
void precise_checks(const row& r, const schema& s, const check_options& options, const lattice_cache& cache,
                    const std::array<int, 3>* lattice, detail::check_list<double>& values, std::array<bool, 56>& pass);

}  // namespace rotproof::validate
