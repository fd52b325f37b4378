#pragma once
// Matrix -> Euler angles nearest to a previous sample: smooth angle series from a sequence of
// orientations, without the jumps of the canonical ranges, and without the jumps that noise
// causes near gimbal lock (docs/conventions.md, "Continuity").

#include <algorithm>
#include <cmath>
#include <limits>

#include "gimbal/convert/matrix_to_euler.hpp"

namespace gimbal {

/// Options of to_euler_nearest: those of to_euler, plus the noise level of the input.
template <class T>
struct ContinuityOptions : EulerOptions<T> {
  /// How far (rotation angle, radians) an input matrix may be from the orientation it
  /// measures. Near gimbal lock a rotation that small moves the undetermined combination of the
  /// outer angles by up to ~2 noise / lock_distance; within that reach the previous sample's
  /// split is kept (see to_euler_nearest). Negative (the default): estimated per matrix from
  /// its own defect, 2 |M^T M - I|_F less kNoiseFloor<T> (detail::input_noise), so that exact
  /// and merely rounded matrices (defect ~ eps) follow the matrix to the last bit; and within
  /// kRoundingLockBand<T> of the pole the split is held whatever the estimate (the rounding of
  /// a computed matrix decides it there). 0: the input is exact; the split follows the matrix
  /// down to lock_tolerance.
  T noise = T(-1);
  /// The input tolerance the caller states (a rotation angle, radians; the front ends pass
  /// their `--tol` / `tol=` when it is given): every output then reproduces its input to
  /// within it, and within it, near the pole, the split nearest to the previous sample is
  /// taken wherever the split's freedom exceeds detail::tolerance_give_up (see
  /// detail::hold_reach). It composes with `noise`: the larger reach of the two is used, so the
  /// output is within max(noise, tolerance). With it, to_euler_series anchors a whole series at
  /// its first sample that determines the split (euler_series.hpp). Negative (the default): not
  /// stated, no such hold, the causal rule.
  T tolerance = T(-1);
};

namespace detail {

/// Orthogonality defect that rounding alone reaches in a matrix computed from angles or a
/// quaternion (a few eps); the noise estimate subtracts it, so such input counts as exact.
/// 16 eps: 3.6e-15 double, 1.9e-6 float. (Rounding is relative: the small entries near the
/// pole keep their digits, so an exact-but-rounded matrix determines the split far better than
/// its defect, an absolute measure, suggests.)
template <class T>
inline constexpr T kNoiseFloor = 16 * std::numeric_limits<T>::epsilon();

/// Lock distance under which the estimated-noise mode keeps the previous split in full: there
/// the rounding of a computed matrix (a few eps, e.g. of to_matrix(q)) turns the undetermined
/// combination arbitrarily. 4 eps: 8.9e-16 double, 4.8e-7 float.
template <class T>
inline constexpr T kRoundingLockBand = 4 * std::numeric_limits<T>::epsilon();

/// Reach given up by hold_split: where the noise allows moving the split by less than this
/// (2^-26 = 1.5e-8 rad double, about sqrt(eps); 2^-6 = 1.6e-2 float, whose angles near the pole
/// are that coarse anyway), the output is the exact solution of the matrix, so that away from
/// the pole exact input gives exact output to the last bit; the reach beyond it is kept, so the
/// hold fades in continuously and lets at most this much of the noise through.
template <class T>
inline constexpr T kSplitSlack = sizeof(T) >= 8 ? T(1.0 / 67108864.0) : T(1.0 / 64.0);

template <class T>
[[nodiscard]] inline EulerAngles<T> unwrap_all(const EulerAngles<T>& e,
                                               const EulerAngles<T>& prev) noexcept {
  return {e.convention, unwrap_near(e.first, prev.first), unwrap_near(e.second, prev.second),
          unwrap_near(e.third, prev.third)};
}

template <class T>
[[nodiscard]] inline T squared_distance(const EulerAngles<T>& a, const EulerAngles<T>& b) noexcept {
  const T d1 = a.first - b.first, d2 = a.second - b.second, d3 = a.third - b.third;
  return d1 * d1 + d2 * d2 + d3 * d3;
}

/// +1 when the pole nearest to e's middle angle determines first + third, -1 when it
/// determines first - third (the same answer as to_euler's `determined` at that pole). In the
/// canonical case (matrix_to_euler.hpp) Tait-Bryan b = +pi/2 fixes a + c and b = -pi/2 fixes
/// a - c, i.e. the sign of sin b; proper b = 0 fixes a + c and b = pi fixes a - c, the sign of
/// cos b. The user's middle angle is middle_sign * b; first and third are a and c (swapped
/// for an extrinsic convention, which leaves sum and difference as they are up to sign).
template <class T>
[[nodiscard]] inline T lock_sign(const EulerAngles<T>& e) noexcept {
  const CanonicalFrame f = canonical_frame(e.convention, LockSplit::third_zero);
  const T s = f.proper ? std::cos(e.second) : T(f.middle_sign) * std::sin(e.second);
  return s >= 0 ? T(1) : T(-1);
}

/// The noise level used for R: `noise` when >= 0, else estimated from R's own defect as
/// 2 |M^T M - I|_F less kNoiseFloor (never below 0). For M = R (I + P) with entry-wise noise P of
/// deviation sigma, M^T M - I ~ P + P^T has Frobenius norm ~ sqrt(24) sigma (4.9 sigma; 5th
/// percentile 2.5 sigma: chi with 6 degrees of freedom), while the rotation the noise adds,
/// the axial vector of (P - P^T) / 2, which no single matrix shows, has angle ~ 1.1 sigma
/// (99th percentile 2.4 sigma). The Frobenius norm is steadier than the largest entry; twice
/// it covers that rotation but in rare samples (measured: none in 40 seeds x 48 noisy pole
/// series, tests/convert/test_euler_continuity.cpp), where the held split then gives way by
/// the excess only.
template <class T>
[[nodiscard]] inline T input_noise(const Mat3<T>& R, T noise) noexcept {
  if (noise >= 0) return noise;
  const Mat3<T> g = R.transpose() * R;
  T sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T d = g(i, j) - (i == j ? T(1) : T(0));
      sum += d * d;
    }
  return std::fmax(T(0), T(2) * std::sqrt(sum) - kNoiseFloor<T>);
}

/// The middle-angle pole nearest to the (possibly unwrapped) middle angle m: pi/2 + k pi
/// (Tait-Bryan) or k pi (proper).
template <class T>
[[nodiscard]] inline T nearest_pole(const Convention& c, T m) noexcept {
  const T offset = c.is_proper() ? T(0) : kHalfPi<T>;
  return offset + kPi<T> * std::round((m - offset) / kPi<T>);
}

/// How far (radians) the undetermined combination may move for an input at distance r from the
/// pole known to within the rotation angle `noise`: 2 asin(noise / r), the whole turn once
/// noise >= r (see hold_split).
template <class T>
[[nodiscard]] inline T split_reach(T r, T noise) noexcept {
  return noise >= r ? kTwoPi<T> : T(2) * std::asin(noise / r);
}

/// The reach given up under a stated tolerance eps (ContinuityOptions::tolerance):
/// sqrt(eps), at least kSplitSlack. kSplitSlack is this rule at eps = machine epsilon (the
/// rounding an exact input carries): 2^-26 = sqrt(2^-52). The freedom of the split within eps,
/// 2 asin(eps / r), falls below sqrt(eps) at r = 2 sqrt(eps) (6.3e-3 rad for eps = 1e-5, 2e-3
/// for 1e-6): farther from the pole the output is the exact solution of the input to the last
/// bit, nearer the hold fades in continuously, and its lag behind the exact solution (in the
/// undetermined combination) is at most 2 asin(eps / r) - sqrt(eps).
template <class T>
[[nodiscard]] inline T tolerance_give_up(T eps) noexcept {
  return std::fmax(kSplitSlack<T>, std::sqrt(eps));
}

/// The noise level to_euler_nearest uses for R at distance r from the pole (radians): `noise`
/// or the estimate from R's defect (input_noise), and within kRoundingLockBand of the pole in
/// the estimated mode the band itself (the split is held in full there).
template <class T>
[[nodiscard]] inline T effective_noise(const Mat3<T>& R, T r, T noise) noexcept {
  if (noise < 0 && r <= kRoundingLockBand<T>) return kRoundingLockBand<T>;
  return input_noise(R, noise);
}

/// e with its split moved toward previous's by at most `reach` (radians, in the undetermined
/// combination; hold_reach says how far the noise or the stated tolerance allows).
///
/// Geometry. Near a pole, with s = lock_sign(e) and u = first - s third the undetermined
/// combination, the rotations of one determined combination form to first order a plane in
/// polar coordinates (r, u / 2), r the middle angle's distance to the pole: moving the split
/// by d (first + d, third - s d, so u + 2 d) turns the matrix by theta with
///   sin(theta / 4) = sin(r / 2) |sin(d / 2)|
/// (exactly: the change is the rotation by r about the middle axis, conjugated by a rotation
/// of d about the first axis, composed with its inverse; the product of their quaternions),
/// i.e. theta is the chord 2 r sin(d / 2) of the circle of radius r. The input sits at
/// (r, u_M / 2) to within a disc of radius `noise`. Kept: previous's u where its ray meets
/// the disc (every ray once r <= noise), at the point of that ray nearest to the input,
/// radius r cos(du / 2) (the middle angle pulled toward the pole, onto it when the cosine is
/// negative); otherwise the ray at the disc's edge, |du| = split_reach(r, noise). The reach
/// used is split_reach less a give-up (hold_reach; none where that is negative: the exact
/// solution). The result is within `noise` of the input (to first order in r) and the
/// determined combination is the input's.
template <class T>
[[nodiscard]] inline EulerAngles<T> hold_split_within(const EulerAngles<T>& e,
                                                      const EulerAngles<T>& previous,
                                                      T reach) noexcept {
  if (!(reach > 0)) return e;
  const T s = lock_sign(e);
  const T gap = (previous.first - s * previous.third) - (e.first - s * e.third);
  const T du = std::clamp(gap, -reach, reach);
  if (du == T(0)) return e;
  const T pull = std::fmax(T(0), std::cos(du / T(2)));
  const T pole = nearest_pole(e.convention, e.second);
  const T middle = pull == T(1) ? e.second : pole + (e.second - pole) * pull;
  return {e.convention, e.first + du / T(2), middle, e.third - s * du / T(2)};
}

/// hold_split_within with the reach of the noise alone: split_reach(r, noise) less
/// kSplitSlack, the whole turn once noise >= r.
template <class T>
[[nodiscard]] inline EulerAngles<T> hold_split(const EulerAngles<T>& e,
                                               const EulerAngles<T>& previous, T r,
                                               T noise) noexcept {
  return hold_split_within(e, previous,
                           noise >= r ? kTwoPi<T> : split_reach(r, noise) - kSplitSlack<T>);
}

/// How far (radians, in the undetermined combination u) to_euler_nearest moves the split of
/// R's exact solution toward the previous sample's, for R at distance r from the pole: the
/// larger of
///   noise:     split_reach(r, n) - kSplitSlack, n = effective_noise(R, r, options.noise);
///   tolerance: split_reach(r, eps) - tolerance_give_up(eps), eps = options.tolerance if > 0;
/// each the whole turn where r <= its level. 0 or less: the exact solution.
///
/// The rule under a stated tolerance eps. By the geometry of hold_split_within, the splits
/// whose rotation lies within eps of R are those with |du| <= split_reach(r, eps) =
/// 2 asin(eps / r) (all of them once r <= eps): the first and third angles individually are
/// determined by R only to asin(eps / r) ~ eps / r, while their combination is determined to
/// eps. Among those splits the one nearest to the previous sample moves u by the gap clamped to
/// the reach: the previous split itself where it is reachable, the reachable split closest to
/// it where it is not (so the output never jumps at the edge of the reach). Where that freedom
/// is small the choice is worth nothing but a lag behind the exact solution, and the give-up
/// returns the exact solution (the angles are determined to better than sqrt(eps) there,
/// r >= 2 sqrt(eps)), fading the hold in continuously nearer the pole. Every output is then
/// within eps of R (rotation angle; first order in r, which the give-up keeps below
/// 2 sqrt(eps): measured <= 0.99995 eps for eps from 1e-3 to 1e-12, plus to_euler's rounding).
template <class T>
[[nodiscard]] inline T hold_reach(const Mat3<T>& R, T r, const ContinuityOptions<T>& o) noexcept {
  const T noise = effective_noise(R, r, o.noise);
  T reach = 0;
  if (noise > 0) reach = noise >= r ? kTwoPi<T> : split_reach(r, noise) - kSplitSlack<T>;
  if (o.tolerance > 0) {
    const T eps = o.tolerance;
    reach = std::fmax(reach, eps >= r ? kTwoPi<T> : split_reach(r, eps) - tolerance_give_up(eps));
  }
  return reach;
}

}  // namespace detail

/// Returns, among the angle triples of `previous.convention` that reproduce R, the one nearest
/// to `previous` (Euclidean distance of the three angles): the primary or alternate solution,
/// each angle moved by a multiple of 2*pi, and, at gimbal lock, the split of the determined
/// sum or difference that moves first and third angle by equal amounts. The angles are not
/// wrapped into the canonical ranges: a slowly turning series stays continuous across +-pi.
///
/// Near gimbal lock the outer angles of a noisy matrix are ill-determined: noise of angle n
/// moves their undetermined combination by up to ~2 n / lock_distance, which on sensor data
/// is radians. Within that reach (detail::hold_split_within, with n from options.noise or the
/// matrix's own defect) the previous sample's value of the undetermined combination is kept
/// and the determined combination is taken from R; within n of the pole, the middle angle is
/// pulled toward it as far as the held split needs. The reach shrinks smoothly to 0 away from
/// the pole, so there is no band edge to jump at. The result reproduces R to within the
/// rotation angle n (plus to_euler's rounding); wherever the reach is under kSplitSlack (for
/// exact input: farther than 1.2e-7 rad from the pole in double) and with noise = 0 it is
/// to_euler's exact solution. An orthonormal matrix or a normalised quaternion shows no
/// defect, whatever its noise: for estimator output state the input's tolerance
/// (options.tolerance), within which the split nearest to `previous` is taken the same way
/// and every result stays (detail::hold_reach; exact farther than 2 sqrt(tolerance) from the
/// pole).
///
/// Same preconditions as to_euler; `previous` must be finite. Same accuracy, plus the rounding
/// of the unwrapped angles themselves (up to eps * |angle| / 2 each once they leave [-pi, pi]).
template <class T>
[[nodiscard]] inline EulerAngles<T> to_euler_nearest(
    const Mat3<T>& R, const EulerAngles<T>& previous,
    const ContinuityOptions<T>& options = {}) noexcept {
  const EulerSolution<T> s = to_euler(R, previous.convention, options);
  if (!s.gimbal_lock) {
    EulerAngles<T> a = detail::unwrap_all(s.angles, previous);
    EulerAngles<T> b = detail::unwrap_all(s.alternate, previous);
    const T r = std::asin(std::fmin(s.lock_distance, T(1)));  // h = sin r
    const T reach = detail::hold_reach(R, r, options);
    if (reach > 0) {
      a = detail::hold_split_within(a, previous, reach);
      b = detail::hold_split_within(b, previous, reach);
    }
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

/// to_euler_nearest with to_euler's options; the noise level is estimated from R.
template <class T>
[[nodiscard]] inline EulerAngles<T> to_euler_nearest(const Mat3<T>& R,
                                                     const EulerAngles<T>& previous,
                                                     const EulerOptions<T>& options) noexcept {
  ContinuityOptions<T> o;
  static_cast<EulerOptions<T>&>(o) = options;
  return to_euler_nearest(R, previous, o);
}

}  // namespace gimbal
