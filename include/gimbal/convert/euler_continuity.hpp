#pragma once
// Matrix -> Euler angles nearest to a previous sample: smooth angle series from a sequence of
// orientations, without the jumps of the canonical ranges.

#include <cmath>

#include "gimbal/convert/matrix_to_euler.hpp"

namespace gimbal {

namespace detail {

template <class T>
[[nodiscard]] inline EulerAngles<T> unwrap_all(const EulerAngles<T>& e, const EulerAngles<T>& prev) noexcept {
  return {e.convention, unwrap_near(e.first, prev.first), unwrap_near(e.second, prev.second),
          unwrap_near(e.third, prev.third)};
}

template <class T>
[[nodiscard]] inline T squared_distance(const EulerAngles<T>& a, const EulerAngles<T>& b) noexcept {
  const T d1 = a.first - b.first, d2 = a.second - b.second, d3 = a.third - b.third;
  return d1 * d1 + d2 * d2 + d3 * d3;
}

}  // namespace detail

/// Returns, among all angle triples of `previous.convention` that give R, the one nearest to
/// `previous` (Euclidean distance of the three angles): the primary or alternate solution,
/// each angle moved by a multiple of 2*pi, and, at gimbal lock, the split of the determined
/// sum or difference that moves first and third angle by equal amounts. The angles are not
/// wrapped into the canonical ranges: a slowly turning series stays continuous across +-pi.
/// Same preconditions as to_euler; `previous` must be finite. Same accuracy, plus the rounding
/// of the unwrapped angles themselves (up to eps * |angle| / 2 each once they leave [-pi, pi]).
template <class T>
[[nodiscard]] inline EulerAngles<T> to_euler_nearest(const Mat3<T>& R, const EulerAngles<T>& previous,
                                                     const EulerOptions<T>& options = {}) noexcept {
  const EulerSolution<T> s = to_euler(R, previous.convention, options);
  if (!s.gimbal_lock) {
    const EulerAngles<T> a = detail::unwrap_all(s.angles, previous);
    const EulerAngles<T> b = detail::unwrap_all(s.alternate, previous);
    return detail::squared_distance(b, previous) < detail::squared_distance(a, previous) ? b : a;
  }
  // first + third = S (or first - third = D) modulo 2 pi: move both by half the gap.
  const T sign = s.determined == LockCombination::sum ? T(1) : T(-1);
  const T prev_combination = previous.first + sign * previous.third;
  const T gap = wrap_angle(s.determined_angle - prev_combination);
  EulerAngles<T> out{previous.convention, previous.first + gap / T(2),
                     unwrap_near(s.angles.second, previous.second),
                     previous.third + sign * gap / T(2)};
  return out;
}

}  // namespace gimbal
