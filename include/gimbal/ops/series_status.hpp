#pragma once
// What went wrong with a series of timed rotations (or of vector pairs), said with the index:
// the status every series function in ops/ returns instead of throwing. docs/series.md.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

// The per-element helpers of the series loops are small but their polynomials make them look
// big to the inliner (which then calls them, spilling every vector: 2x slower under LTO);
// this keeps them inlined into the loop.
#if defined(__GNUC__)
#define GIMBAL_SERIES_INLINE inline __attribute__((always_inline))
#else
#define GIMBAL_SERIES_INLINE inline
#endif

namespace gimbal {

enum class SeriesError : std::uint8_t {
  none,                 ///< valid input; the outputs are filled
  too_few,              ///< fewer samples (or pairs) than the function needs; index = the count
  non_finite_time,      ///< times[index] is NaN or infinite
  non_increasing_time,  ///< times[index] <= times[index - 1] (repeated or decreasing)
  non_finite_value,     ///< element `index` of the rotations or vectors has a NaN or Inf
  zero_vector,          ///< vector pair `index` has a zero vector (no direction)
  negative_weight,      ///< weights[index] < 0 or NaN
  zero_weights,         ///< every weight is zero (index = the count)
  degenerate,           ///< the pairs do not determine a rotation (all parallel, to `measured`)
  out_of_range,         ///< query time `index` lies outside [times[0], times[n - 1]]
};

/// The outcome of a series function: converts to true only when the input was valid.
/// `index` names the offending element (meaning per error above); `measured` carries the
/// measured quantity where one applies (the relative gap of a degenerate Wahba problem).
struct SeriesStatus {
  SeriesError error = SeriesError::none;
  std::size_t index = 0;
  double measured = 0;

  [[nodiscard]] explicit constexpr operator bool() const noexcept {
    return error == SeriesError::none;
  }
  /// A short English description of `error`, without the index (front ends add it).
  [[nodiscard]] constexpr const char* reason() const noexcept {
    switch (error) {
      case SeriesError::none:
        return "valid";
      case SeriesError::too_few:
        return "too few samples";
      case SeriesError::non_finite_time:
        return "time is NaN or infinite";
      case SeriesError::non_increasing_time:
        return "times are not strictly increasing";
      case SeriesError::non_finite_value:
        return "value is NaN or infinite";
      case SeriesError::zero_vector:
        return "zero vector (no direction)";
      case SeriesError::negative_weight:
        return "weight is negative or NaN";
      case SeriesError::zero_weights:
        return "all weights are zero";
      case SeriesError::degenerate:
        return "the vector pairs do not determine a rotation";
      case SeriesError::out_of_range:
        return "time outside the range of the samples";
    }
    return "unknown";
  }
};

/// Checks that times[0..n) are finite and strictly increasing, and that n >= min_count.
template <class T>
[[nodiscard]] inline SeriesStatus check_series_times(const T* times, std::size_t n,
                                                     std::size_t min_count) noexcept {
  if (n < min_count) return {SeriesError::too_few, n, 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(times[i])) return {SeriesError::non_finite_time, i, 0};
    if (i > 0 && !(times[i] > times[i - 1])) return {SeriesError::non_increasing_time, i, 0};
  }
  return {};
}

namespace detail {

template <class T>
[[nodiscard]] constexpr bool finite_quaternion(const Quaternion<T>& q) noexcept {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
         std::isfinite(q.z());
}

/// The inverse of a 3x3 matrix by its adjugate (the small systems of the series functions;
/// callers make sure the matrix is well conditioned).
template <class T>
[[nodiscard]] inline Mat3<T> inverse3(const Mat3<T>& m) noexcept {
  const Mat3<T> adj = Mat3<T>::from_rows(
      m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1), m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2),
      m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1), m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2),
      m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0), m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2),
      m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0), m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1),
      m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
  return (T(1) / determinant(m)) * adj;
}

}  // namespace detail

}  // namespace gimbal
