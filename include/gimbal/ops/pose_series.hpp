#pragma once
// Interpolation of a timed series of poses: ScLERP or decoupled between the two samples that
// bracket each query time.

#include <algorithm>
#include <cstddef>

#include "gimbal/core/pose.hpp"
#include "gimbal/ops/pose_interpolation.hpp"

namespace gimbal {

/// How a pose series is interpolated between its samples (ops/pose_interpolation.hpp).
enum class PoseInterpolation : unsigned char {
  sclerp,     ///< screw-linear: constant twist between samples
  decoupled,  ///< slerp of the rotation, straight line of the translation
};

/// The pose at time `t` of the series (times[i], poses[i]), i < n: `times` strictly increasing,
/// n >= 1, t within [times[0], times[n-1]] (the front ends check both). The samples that
/// bracket t are found by binary search and interpolated at s = (t - t0) / (t1 - t0); at a
/// sample time the sample is returned exactly.
template <class T>
[[nodiscard]] inline Pose<T> interpolate_pose_series(const T* times, const Pose<T>* poses,
                                                     std::size_t n, T t,
                                                     PoseInterpolation method) noexcept {
  if (n == 1 || !(t > times[0])) return poses[0];
  const T* hi = std::lower_bound(times, times + n, t);  // first time >= t
  if (hi == times + n) return poses[n - 1];
  const std::size_t j = static_cast<std::size_t>(hi - times);
  if (*hi == t) return poses[j];
  const T s = (t - times[j - 1]) / (times[j] - times[j - 1]);
  return method == PoseInterpolation::sclerp ? sclerp(poses[j - 1], poses[j], s)
                                             : interpolate_decoupled(poses[j - 1], poses[j], s);
}

}  // namespace gimbal
