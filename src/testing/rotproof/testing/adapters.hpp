/// @file
/// The rotation types tests hold, read into the plain arrays validate checks: matrices (row-major
/// entries), quaternions (w x y z) and angle triples, from std::array, Eigen or glm types without
/// including Eigen or glm (each is recognised by the members it has).
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace rotproof::testing {

/// A square rotation matrix read entry by entry: size 3, or 4 (an affine 4x4 whose rotation block
/// and bottom row validate checks), entries row-major (m00 m01 m02 m10 ...).
struct matrix_entries {
  int size = 3;
  std::array<double, 16> rows{};  ///< the first size * size are used
};

namespace detail {

template <class...>
using void_t = void;

// Eigen's dense matrices: compile-time rows and columns, entries through m(r, c).
template <class T, class = void>
struct is_eigen_matrix : std::false_type {};
template <class T>
struct is_eigen_matrix<T, void_t<decltype(T::RowsAtCompileTime), decltype(T::ColsAtCompileTime),
                                 decltype(double(std::declval<const T&>()(0, 0)))>> : std::true_type {};

template <class T, class = void>
struct is_eigen_square : std::false_type {};
template <class T>
struct is_eigen_square<T, std::enable_if_t<is_eigen_matrix<T>::value>>
    : std::bool_constant<T::RowsAtCompileTime == T::ColsAtCompileTime && T::RowsAtCompileTime != 1> {};

// glm's matrices: a column type, m[col][row], length() columns. Column-major, unlike Eigen's API.
template <class T, class = void>
struct is_glm_matrix : std::false_type {};
template <class T>
struct is_glm_matrix<T, void_t<typename T::col_type, typename T::row_type, decltype(T::length()),
                               decltype(double(std::declval<const T&>()[0][0]))>> : std::true_type {};

// Eigen's quaternions: w(), x(), y(), z() are member functions. Eigen's vectors (and, to the
// compiler, its matrices) have them too, so whatever has a compile-time size is left out.
template <class T, class = void>
struct is_eigen_quaternion : std::false_type {};
template <class T>
struct is_eigen_quaternion<T, void_t<decltype(double(std::declval<const T&>().w())),
                                     decltype(double(std::declval<const T&>().x()))>>
    : std::bool_constant<!is_eigen_matrix<T>::value> {};

// glm's quaternions: w, x, y, z are data members. A glm vec4 has them too but is no quaternion
// (its order is the caller's guess), so a type with glm's bool_type is left out.
template <class T, class = void>
struct has_bool_type : std::false_type {};
template <class T>
struct has_bool_type<T, void_t<typename T::bool_type>> : std::true_type {};
template <class T, class = void>
struct is_glm_quaternion : std::false_type {};
template <class T>
struct is_glm_quaternion<T, void_t<decltype(double(std::declval<const T&>().w)), decltype(double(std::declval<const T&>().x)),
                                   decltype(double(std::declval<const T&>().y)), decltype(double(std::declval<const T&>().z))>>
    : std::bool_constant<!has_bool_type<T>::value> {};

// A vector of three: Eigen (SizeAtCompileTime), glm (static length()), indexed with v[i].
template <class T, class = void>
struct eigen_size : std::integral_constant<int, 0> {};
template <class T>
struct eigen_size<T, void_t<decltype(T::SizeAtCompileTime), decltype(double(std::declval<const T&>()[0]))>>
    : std::integral_constant<int, int(T::SizeAtCompileTime)> {};
template <class T, class = void>
struct glm_length : std::integral_constant<int, 0> {};
template <class T>
struct glm_length<T, void_t<decltype(T::length()), decltype(double(std::declval<const T&>()[0])), typename T::bool_type>>
    : std::integral_constant<int, int(T::length())> {};

// The rows of an Eigen or glm square matrix.
template <class M>
constexpr int square_size() {
  if constexpr (is_eigen_matrix<M>::value) {
    return int(M::RowsAtCompileTime);
  } else {
    return int(M::length());
  }
}

template <class T>
struct always_false : std::false_type {};

}  // namespace detail

/// The entries of a rotation matrix: std::array<double, 9> or <double, 16> (row-major),
/// std::array<std::array<double, 3>, 3> (rows), Eigen::Matrix3d / Matrix4d and other fixed-size
/// Eigen matrices (m(r, c)), glm::dmat3 / mat3 / dmat4 / mat4 (m[col][row]).
template <class M>
matrix_entries read_matrix(const M& m) {
  matrix_entries out;
  if constexpr (std::is_same_v<M, std::array<double, 9>> || std::is_same_v<M, std::array<double, 16>>) {
    out.size = m.size() == 9 ? 3 : 4;
    for (std::size_t k = 0; k < m.size(); ++k) out.rows[k] = m[k];
  } else if constexpr (std::is_same_v<M, std::array<std::array<double, 3>, 3>>) {
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) out.rows[3 * r + c] = m[r][c];
  } else if constexpr (detail::is_eigen_matrix<M>::value) {
    static_assert(M::RowsAtCompileTime == M::ColsAtCompileTime && (M::RowsAtCompileTime == 3 || M::RowsAtCompileTime == 4),
                  "rotproof::testing: an Eigen rotation matrix is 3x3 or 4x4 of fixed size");
    out.size = int(M::RowsAtCompileTime);
    for (int r = 0; r < out.size; ++r)
      for (int c = 0; c < out.size; ++c) out.rows[std::size_t(out.size * r + c)] = double(m(r, c));
  } else if constexpr (detail::is_glm_matrix<M>::value) {
    static_assert(M::length() == M::col_type::length() && (M::length() == 3 || M::length() == 4),
                  "rotproof::testing: a glm rotation matrix is mat3 or mat4");
    out.size = int(M::length());
    for (int r = 0; r < out.size; ++r)
      for (int c = 0; c < out.size; ++c) out.rows[std::size_t(out.size * r + c)] = double(m[c][r]);
  } else {
    static_assert(detail::always_false<M>::value,
                  "rotproof::testing: not a matrix type it knows (std::array<double, 9> row-major, Eigen, glm)");
  }
  return out;
}

/// The 3x3 rotation block of a matrix, row-major: what the conformance drivers hand to validate.
template <class M>
std::array<double, 9> rotation_block(const M& m) {
  const matrix_entries e = read_matrix(m);
  std::array<double, 9> out{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) out[3 * r + c] = e.rows[std::size_t(e.size) * r + c];
  return out;
}

/// A matrix of type M built from a row-major 3x3 rotation (a 4x4 gets it as its rotation block
/// and the identity elsewhere): how a matrix -> angles function gets rotproof's test matrices in
/// its own type. M is default-constructible and written as it is read (m(r, c) or m[col][row]).
template <class M>
M make_matrix(const std::array<double, 9>& rows) {
  if constexpr (std::is_same_v<M, std::array<double, 9>>) {
    return rows;
  } else if constexpr (std::is_same_v<M, std::array<std::array<double, 3>, 3>>) {
    M m{};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) m[r][c] = rows[3 * r + c];
    return m;
  } else if constexpr (detail::is_eigen_matrix<M>::value || detail::is_glm_matrix<M>::value) {
    M m{};
    constexpr int n = detail::square_size<M>();
    static_assert(n == 3 || n == 4, "rotproof::testing: a rotation matrix is 3x3 or 4x4");
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double v = r < 3 && c < 3 ? rows[std::size_t(3 * r + c)] : (r == c ? 1.0 : 0.0);
        if constexpr (detail::is_eigen_matrix<M>::value) {
          m(r, c) = static_cast<typename M::Scalar>(v);
        } else {
          m[c][r] = static_cast<typename M::value_type>(v);
        }
      }
    return m;
  } else {
    static_assert(detail::always_false<M>::value,
                  "rotproof::testing: cannot build this matrix type (std::array<double, 9> row-major, Eigen, glm)");
  }
}

/// A quaternion as (w, x, y, z): std::array<double, 4> (w first), Eigen::Quaternion (w(), x(),
/// y(), z()), glm::qua / dquat / quat (members w, x, y, z, whatever its storage order).
template <class Q>
std::array<double, 4> read_quaternion(const Q& q) {
  if constexpr (std::is_same_v<Q, std::array<double, 4>>) {
    return q;
  } else if constexpr (detail::is_eigen_quaternion<Q>::value) {
    return {double(q.w()), double(q.x()), double(q.y()), double(q.z())};
  } else if constexpr (detail::is_glm_quaternion<Q>::value) {
    return {double(q.w), double(q.x), double(q.y), double(q.z)};
  } else {
    static_assert(detail::always_false<Q>::value,
                  "rotproof::testing: not a quaternion type it knows (std::array<double, 4> w first, Eigen, glm)");
  }
}

/// Three angles in the convention's order: std::array<double, 3>, Eigen::Vector3d (or any fixed
/// Eigen vector of three), glm::dvec3 / vec3.
template <class A>
std::array<double, 3> read_angles(const A& a) {
  if constexpr (std::is_same_v<A, std::array<double, 3>>) {
    return a;
  } else if constexpr (detail::eigen_size<A>::value == 3 || detail::glm_length<A>::value == 3) {
    return {double(a[0]), double(a[1]), double(a[2])};
  } else {
    static_assert(detail::always_false<A>::value,
                  "rotproof::testing: not three angles (std::array<double, 3>, an Eigen or glm vector of three)");
  }
}

/// Whether read_matrix / read_quaternion take the type: how the matchers tell which one they got.
template <class T>
constexpr bool is_matrix_v = std::is_same_v<T, std::array<double, 9>> || std::is_same_v<T, std::array<double, 16>> ||
                             std::is_same_v<T, std::array<std::array<double, 3>, 3>> ||
                             detail::is_eigen_square<T>::value || detail::is_glm_matrix<T>::value;
template <class T>
constexpr bool is_quaternion_v = std::is_same_v<T, std::array<double, 4>> || detail::is_eigen_quaternion<T>::value ||
                                 detail::is_glm_quaternion<T>::value;

}  // namespace rotproof::testing
