#pragma once
// Rotation matrix -> Euler angles, for all 24 conventions: both solutions, gimbal lock made
// explicit, exact to rounding everywhere (docs/conventions.md, "Matrix to Euler angles").
//
// Method. Every convention is reduced to one of two canonical cases by a signed permutation of
// the axes (a proper rotation Q, so angles keep their sign except where noted):
//   Tait-Bryan  R_i(a) R_j(b) R_k(c)  ->  M = Q R Q^T = Rx(a) Ry(+-b) Rz(c)
//   proper      R_i(a) R_j(b) R_i(c)  ->  M = Q R Q^T = Rx(a) Ry(b)   Rx(c)
// and an extrinsic sequence is the intrinsic reversed one with the angles reversed.
// In the canonical case
//   a = atan2(-m12, m22) (Tait-Bryan)  or  atan2(m10, -m20) (proper),
//   h = hypot of that pair = |cos b| (Tait-Bryan) or |sin b| (proper),
//   b = atan2(m02, h)                  or  atan2(h, m00),
// and c is read from N = Rx(-a) M, which equals Ry(b) Rz(c) or Ry(b) Rx(c) exactly (taken as
// h N, from h (cos a, sin a) = (xa, ya), since atan2 ignores the positive factor):
//   c = atan2(n10, n11)                or  atan2(-n12, n11).
// No asin appears (erratum E7 of [1]), and because c is taken after removing the first rotation
// (the approach of Eigen's Matrix::eulerAngles), the three angles reproduce the matrix to
// rounding even when a is ill-determined near gimbal lock: whatever a the noisy entries give,
// c absorbs it. The alternate solution uses the other sign of h ([1]'s second branch,
// erratum E3). At gimbal lock (h <= tolerance) only a + c or a - c is defined (errata E4, E6);
// it is split by policy.

#include <cmath>
#include <limits>

#include "gimbal/core/assert.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/scalar.hpp"

namespace gimbal {

/// Which angle is set to zero at gimbal lock; "first" and "third" are in the order of the
/// convention's letters, as the user wrote them.
enum class LockSplit : std::uint8_t {
  third_zero,  ///< third angle = 0, first angle carries the determined combination (SciPy)
  first_zero,  ///< first angle = 0, third angle carries it
};

/// At gimbal lock, which combination of the outer angles the matrix determines.
enum class LockCombination : std::uint8_t {
  none,        ///< not at gimbal lock: all three angles are determined
  sum,         ///< first + third is determined
  difference,  ///< first - third is determined
};

/// Tolerance under which a matrix counts as exactly at gimbal lock, on the quantity
/// |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper Euler) read off the matrix.
///
/// At lock the outer angles are split by policy (third = 0 by default). Forcing that split
/// on a matrix whose distance from the pole is c moves it by at most 2*sqrt(2)*c in
/// Frobenius norm (measured: the worst ratio over all 24 conventions, both splits, is
/// 2.8284), so a tolerance of one machine epsilon keeps the forced split within 6.3e-16
/// (double) and 3.4e-7 (float): inside the 1e-15 / 1e-6 round-trip tolerances. Matrices further
/// from the pole are decomposed exactly, however ill-conditioned, so no larger tolerance is
/// needed; EulerSolution::lock_distance lets callers warn earlier.
template <class T>
inline constexpr T kLockTolerance = std::numeric_limits<T>::epsilon();

template <class T>
struct EulerOptions {
  /// Gimbal lock when |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper) <= this.
  /// The default, kLockTolerance<T> = machine epsilon, is the largest value that keeps the
  /// forced split within the round-trip tolerance (above).
  T lock_tolerance = kLockTolerance<T>;
  LockSplit split = LockSplit::third_zero;
};

/// The result of matrix -> Euler angles.
template <class T>
struct EulerSolution {
  /// Primary solution. Tait-Bryan: middle angle in [-pi/2, pi/2]; proper Euler: middle angle
  /// in [0, pi]; outer angles in (-pi, pi].
  EulerAngles<T> angles;
  /// The other solution ([1]'s second branch): Tait-Bryan middle angle pi - b, proper -b,
  /// each outer angle moved by pi, all written back into (-pi, pi]. Equal to `angles` at lock.
  EulerAngles<T> alternate;
  /// True when the matrix is within `lock_tolerance` of gimbal lock; the split policy chose
  /// the outer angles.
  bool gimbal_lock = false;
  /// At lock, the combination of first and third angle the matrix determines; else none.
  LockCombination determined = LockCombination::none;
  /// At lock, the value of that combination in (-pi, pi]; 0 otherwise.
  T determined_angle = 0;
  /// |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper) as read off the matrix: how far the
  /// matrix is from gimbal lock. Near 0 the outer angles are ill-conditioned (they change fast
  /// with the matrix), although still exact for this matrix.
  T lock_distance = 0;
};

namespace detail {

template <class T>
[[nodiscard]] constexpr T no_minus_pi(T a) noexcept {
  return a == -kPi<T> ? kPi<T> : a;
}

template <class T>
struct CanonicalAngles {
  T a, b, c;
  bool lock;
  T h;
};

/// Solves M = Rx(a) Ry(b) Rz(c) (proper = false) or M = Rx(a) Ry(b) Rx(c) (proper = true).
/// branch = +1 gives the primary solution, -1 the alternate. At lock (h <= tol), `first_zero`
/// sets a = 0, otherwise c = 0.
template <class T>
[[nodiscard]] inline CanonicalAngles<T> solve_canonical(const Mat3<T>& M, bool proper, T branch,
                                                        bool first_zero, T tol) noexcept {
  // (ya, xa) = h * (sin a, cos a).
  const T ya = proper ? M(1, 0) : -M(1, 2);
  const T xa = proper ? -M(2, 0) : M(2, 2);
  const T h = std::sqrt(ya * ya + xa * xa);
  const T b = proper ? std::atan2(branch * h, M(0, 0)) : std::atan2(M(0, 2), branch * h);
  T a, ca, sa;
  const bool lock = h <= tol;  // false for NaN: NaN propagates through the regular path
  if (!lock) {
    // (ca, sa) = h (cos a, sin a): c below is an atan2 of a linear combination of them, and
    // atan2 does not see the common factor h > 0, so the de-rotation needs no division.
    ca = branch * xa;
    sa = branch * ya;
    a = std::atan2(sa, ca);
  } else if (!first_zero) {
    // c = 0: M = Rx(a) Ry(b) in both cases, so m21 = sin a and m11 = cos a.
    return {no_minus_pi(std::atan2(M(2, 1), M(1, 1))), b, T(0), true, h};
  } else {
    a = 0;
    ca = 1;
    sa = 0;
  }
  // Rows 1 and 2 of N = Rx(-a) M (times h away from lock); N is Ry(b) Rz(c) or Ry(b) Rx(c).
  const T n10 = ca * M(1, 0) + sa * M(2, 0);
  const T n11 = ca * M(1, 1) + sa * M(2, 1);
  const T n12 = ca * M(1, 2) + sa * M(2, 2);
  const T c = proper ? std::atan2(-n12, n11) : std::atan2(n10, n11);
  return {no_minus_pi(a), no_minus_pi(b), no_minus_pi(c), lock, h};
}

/// The signed permutation that takes a convention to its canonical case (header comment):
/// canonical index a stands for axis p[a] with sign q[a], so M(r, s) = q[r] q[s] R(p[r], p[s])
/// with det Q = +1. Shared by to_euler and the batch kernels, so both take the same path.
struct CanonicalFrame {
  int p[3];         ///< axis index (0, 1, 2 = x, y, z) behind canonical index 0, 1, 2
  int q[3];         ///< its sign, +-1
  bool proper;      ///< canonical Rx Ry Rx (else Rx Ry Rz)
  bool reversed;    ///< extrinsic: the user's angles are the intrinsic ones reversed
  bool first_zero;  ///< at lock, the canonical first angle is the one set to 0
  int middle_sign;  ///< the middle angle is middle_sign times the canonical one
};

[[nodiscard]] constexpr CanonicalFrame canonical_frame(const Convention& conv,
                                                       LockSplit split) noexcept {
  const Convention ic = conv.as_intrinsic();
  const bool reversed = !conv.is_intrinsic();
  const bool proper = ic.is_proper();
  const int i = index(ic.axes[0]);
  const int j = index(ic.axes[1]);
  const int k = 3 - i - j;
  const bool even = (j - i + 3) % 3 == 1;  // (i, j, k) a cyclic permutation of (x, y, z)
  // Q e_i = e_0, Q e_j = q1 e_1, Q e_k = q2 e_2: an odd permutation takes one sign flip to
  // keep det Q = +1, on e_1 for Tait-Bryan (the middle angle changes sign; its range is
  // symmetric) and on e_2 for proper Euler (axis k does not appear: no angle changes).
  // The user's "first" is the intrinsic third angle when the convention is extrinsic.
  return {{i, j, k},
          {1, (!even && !proper) ? -1 : 1, (!even && proper) ? -1 : 1},
          proper,
          reversed,
          (split == LockSplit::first_zero) != reversed,
          (!even && !proper) ? -1 : 1};
}

}  // namespace detail

/// Decomposes the rotation matrix `R` into Euler angles of convention `conv`.
///
/// Precondition: R is a rotation (orthogonal, det +1) to within rounding; check user input
/// with is_rotation() first. `conv` is valid (GIMBAL_ASSERT). For such R this never fails, never
/// returns NaN, and both solutions reproduce R to rounding (Frobenius error <= ~4 ulp;
/// docs/guarantees.md). A NaN or infinite entry, wherever it is, gives NaN for all angles of both
/// solutions (gimbal_lock false). At gimbal lock the third angle is 0 by default (see LockSplit)
/// and `determined` says which combination of first and third the matrix fixes.
template <class T>
[[nodiscard]] inline EulerSolution<T> to_euler(const Mat3<T>& R, const Convention& conv,
                                               const EulerOptions<T>& options = {}) noexcept {
  GIMBAL_ASSERT(conv.is_valid(), "to_euler: a valid convention (Convention::is_valid)");
  // Each convention reads only some entries; a NaN/Inf in one it skips must not vanish. An
  // invalid convention (a violated precondition) gets the same all-NaN answer rather than an
  // out-of-range axis index.
  bool bad_input = !conv.is_valid();
  for (const T v : R.m) bad_input = bad_input || !std::isfinite(v);
  if (bad_input) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EulerSolution<T> bad;
    bad.angles = bad.alternate = EulerAngles<T>{conv, nan, nan, nan};
    bad.lock_distance = nan;
    return bad;
  }
  const detail::CanonicalFrame f = detail::canonical_frame(conv, options.split);
  const bool proper = f.proper, reversed = f.reversed, first_zero = f.first_zero;
  const T middle_sign = T(f.middle_sign);
  Mat3<T> M;
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s) M(r, s) = T(f.q[r] * f.q[s]) * R(f.p[r], f.p[s]);

  auto to_user = [&](const detail::CanonicalAngles<T>& s) {
    const T b = detail::no_minus_pi(middle_sign * s.b);
    return reversed ? EulerAngles<T>{conv, s.c, b, s.a} : EulerAngles<T>{conv, s.a, b, s.c};
  };

  const auto primary = detail::solve_canonical(M, proper, T(1), first_zero, options.lock_tolerance);
  EulerSolution<T> out;
  out.angles = to_user(primary);
  out.lock_distance = primary.h;
  out.gimbal_lock = primary.lock;
  if (!primary.lock) {
    out.alternate =
        to_user(detail::solve_canonical(M, proper, T(-1), first_zero, options.lock_tolerance));
    return out;
  }
  out.alternate = out.angles;
  // Canonical Tait-Bryan: b = +pi/2 fixes a + c, b = -pi/2 fixes a - c.
  // Canonical proper: b = 0 fixes a + c, b = pi fixes a - c.
  const bool sum = proper ? primary.b < kHalfPi<T> : primary.b > 0;
  out.determined = sum ? LockCombination::sum : LockCombination::difference;
  out.determined_angle =
      wrap_angle(sum ? out.angles.first + out.angles.third : out.angles.first - out.angles.third);
  return out;
}

}  // namespace gimbal
