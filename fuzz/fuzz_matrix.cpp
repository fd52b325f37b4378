// Fuzz target: matrix -> Euler angles / quaternion, is_rotation and nearest_rotation, on
// arbitrary bit patterns, in double and float.
//
// Input: byte 0 picks how the rest becomes a matrix (mode), so that accepted rotations, near
// gimbal lock and at the tolerance edge, are reached as often as raw bit patterns:
//   0 raw:        the next 72 bytes are 9 doubles, the same bytes read as 9 floats;
//   1 rotation:   4 int16 -> a quaternion -> its matrix (long double, rounded), then perturbed;
//   2 signed:     entries in {-1, 0, 1} (signed permutations, reflections, junk), perturbed;
//   3 near lock:  an Euler triple of one of the 24 conventions at a pole +- 10^-k, perturbed;
//   4 specials:   each entry from a table of special values (NaN, +-Inf, subnormals, max, ...).
// "Perturbed": each entry += int8 * 2^-e with e from the input (double 2^-10..2^-70, float
// 2^-5..2^-35), so the orthogonality error sweeps across the is_rotation tolerance.
//
// Properties (abort on violation), for T = double and float:
// - is_rotation(M): defect non_finite exactly when an entry is NaN or Inf; otherwise the
//   reported orthogonality error and determinant agree with a long-double recomputation, and
//   the verdict (none / not_orthogonal / reflection) is the one that recomputation gives, up
//   to the rounding of the T computation; bool(check) == (defect == none); reason() non-empty.
// - if accepted: for all 24 conventions and both lock splits, to_euler gives finite angles in
//   the documented ranges, a consistent gimbal-lock report, and both solutions map back to M
//   within tol_rt = roundtrip(T) + kOrthogonalityGain * orthogonality_error (Frobenius,
//   long double); to_quaternion(M) is finite, unit to 8 eps, w >= 0, and maps back within the
//   same tol_rt; to_euler(quaternion) maps back within 2 roundtrip(T) + 2 gain * error.
// - nearest_rotation(M) of any finite M with max |entry| in [2^-400, 2^400] (double) /
//   [2^-40, 2^40] (float) is a rotation to rounding and is no farther from M than the identity
//   or the to_quaternion(M) rotation (docs/guarantees.md, "Nearest rotation").
// - every other entry point (to_euler on any input, to_axis_angle, to_rotvec, orthonormalize)
//   runs without undefined behaviour on any bit pattern.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "fuzz_check.hpp"
#include "gimbal/gimbal.hpp"

namespace {

using namespace gimbal;
using LD = long double;

/// Round-trip budget of a rotation to rounding: the library's tolerance (docs/guarantees.md).
template <class T>
constexpr LD kRoundtrip = sizeof(T) >= 8 ? 1e-15L : 1e-6L;

/// A matrix accepted with orthogonality error e (max |M^T M - I|) is reproduced by to_euler
/// and to_quaternion within kRoundtrip + kOrthogonalityGain * e. A rotation can do no better
/// than the distance from M to SO(3), which is about |M^T M - I|_F / 2 <= 1.5 e; measured worst
/// gain over 2e5 perturbed rotations (tests GuaranteesAccuracy.NonOrthogonalInputGain): 1.9
/// (Euler), 2.7 (quaternion). 4 leaves a margin; fuzzing has not exceeded it.
constexpr LD kOrthogonalityGain = 4;

/// to_matrix of a normalised quaternion is orthogonal, det 1, to this many eps: measured worst
/// 12.3 (double) / 11.6 (float) over 2e6 random quaternions (GuaranteesAccuracy.
/// QuaternionToMatrixOrthogonal); nearest_rotation returns such a matrix.
constexpr LD kMatrixOfUnitQuaternion = 16;

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::size_t pos = 0;
  template <class U>
  U take() {
    unsigned char buf[sizeof(U)] = {};
    for (std::size_t k = 0; k < sizeof(U) && pos < n; ++k) buf[k] = p[pos++];
    U v;
    std::memcpy(&v, buf, sizeof(U));
    return v;
  }
};

template <class T>
Mat3<T> round_to(const Mat3<LD>& a) {
  Mat3<T> r;
  for (std::size_t k = 0; k < 9; ++k) r.m[k] = static_cast<T>(a.m[k]);
  return r;
}

template <class T>
void perturb(Mat3<T>& m, Reader& in) {
  const int lo = sizeof(T) >= 8 ? 10 : 5;
  for (T& v : m.m) {
    const auto d = in.take<std::int8_t>();
    const int e = lo + in.take<std::uint8_t>() % 61 / (sizeof(T) >= 8 ? 1 : 2);
    v += static_cast<T>(std::ldexp(static_cast<LD>(d), -e));
  }
}

template <class T>
Mat3<T> special_matrix(Reader& in) {
  using L = std::numeric_limits<T>;
  const T table[] = {T(0),
                     -T(0),
                     T(1),
                     T(-1),
                     L::quiet_NaN(),
                     L::infinity(),
                     -L::infinity(),
                     L::min(),
                     L::denorm_min(),
                     -L::denorm_min(),
                     L::max(),
                     -L::max(),
                     L::epsilon(),
                     T(0.5),
                     T(0.70710678118654752440L),
                     T(-0.70710678118654752440L),
                     T(1) + L::epsilon(),
                     T(1) - L::epsilon() / 2,
                     T(2),
                     T(1e-30L)};
  Mat3<T> m;
  for (T& v : m.m) v = table[in.take<std::uint8_t>() % (sizeof(table) / sizeof(table[0]))];
  return m;
}

/// The matrix of mode `mode`; double and float are built from the same bytes.
template <class T>
Mat3<T> build(int mode, const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  switch (mode) {
    case 0: {
      Mat3<T> m;
      for (T& v : m.m) v = in.take<T>();
      return m;
    }
    case 1: {
      LD c[4];
      for (LD& v : c) v = in.take<std::int16_t>();
      if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) c[0] = 1;
      const auto q = Quaternion<LD>::from_wxyz(c[0], c[1], c[2], c[3]).normalized();
      Mat3<T> m = round_to<T>(to_matrix(q));
      perturb(m, in);
      return m;
    }
    case 2: {
      Mat3<T> m;
      for (T& v : m.m) v = static_cast<T>(in.take<std::uint8_t>() % 3) - T(1);
      if (in.take<std::uint8_t>() & 1) perturb(m, in);
      return m;
    }
    case 3: {
      const auto convs = all_conventions();
      const Convention conv = convs[in.take<std::uint8_t>() % 24];
      const LD pole = conv.is_proper() ? (in.take<std::uint8_t>() & 1 ? kPi<LD> : 0.0L)
                                       : (in.take<std::uint8_t>() & 1 ? kHalfPi<LD> : -kHalfPi<LD>);
      const auto k = in.take<std::uint8_t>();
      const LD offset = k % 17 == 0 ? 0.0L : (k & 0x80 ? -1 : 1) * std::pow(10.0L, -LD(k % 17));
      const LD a = in.take<std::int16_t>() * (kPi<LD> / 32768),
               c = in.take<std::int16_t>() * (kPi<LD> / 32768);
      Mat3<T> m = round_to<T>(to_matrix(EulerAngles<LD>{conv, a, pole + offset, c}));
      if (in.take<std::uint8_t>() & 1) perturb(m, in);
      return m;
    }
    default:
      return special_matrix<T>(in);
  }
}

template <class T>
LD frobenius(const Mat3<LD>& a, const Mat3<T>& b) {
  LD s = 0;
  for (std::size_t k = 0; k < 9; ++k) {
    const LD d = a.m[k] - static_cast<LD>(b.m[k]);
    s += d * d;
  }
  return std::sqrt(s);
}

template <class T>
Mat3<LD> widen(const Mat3<T>& a) {
  Mat3<LD> r;
  for (std::size_t k = 0; k < 9; ++k) r.m[k] = a.m[k];
  return r;
}

template <class T>
EulerAngles<LD> widen(const EulerAngles<T>& e) {
  return {e.convention, e.first, e.second, e.third};
}

template <class T>
void print_matrix(const Mat3<T>& m) {
  std::fprintf(stderr, "  M =");
  for (T v : m.m) std::fprintf(stderr, " %.17Lg", static_cast<LD>(v));
  std::fprintf(stderr, "\n");
}

template <class T>
const char* type_name() {
  return sizeof(T) >= 8 ? "double" : "float";
}

/// max |M^T M - I| and det M in long double, and the largest column norm squared.
struct Exact {
  LD orthogonality, det, max_col2;
};
Exact exact_check(const Mat3<LD>& m) {
  Exact out{0, determinant(m), 0};
  const Mat3<LD> g = m.transpose() * m;
  for (int i = 0; i < 3; ++i) {
    out.max_col2 = std::fmax(out.max_col2, g(i, i));
    for (int j = 0; j < 3; ++j)
      out.orthogonality = std::fmax(out.orthogonality, std::abs(g(i, j) - (i == j)));
  }
  return out;
}

template <class T>
bool in_canonical_outer(T a) {
  return a > -kPi<T> && a <= kPi<T>;
}

template <class T>
void check_euler(const Mat3<T>& M, const Convention& conv, LockSplit split, LD tol_rt) {
  EulerOptions<T> opt;
  opt.split = split;
  const EulerSolution<T> s = to_euler(M, conv, opt);
  const char* name = type_name<T>();
  const std::string cname = conv.name();
  const T angles[6] = {s.angles.first,    s.angles.second,    s.angles.third,
                       s.alternate.first, s.alternate.second, s.alternate.third};
  for (T a : angles) {
    if (!(std::isfinite(a) && in_canonical_outer(a))) print_matrix(M);
    GIMBAL_FUZZ_CHECK(std::isfinite(a) && in_canonical_outer(a), "%s %s: angle %.17g", name,
                      cname.c_str(), static_cast<double>(a));
  }
  const T mid = s.angles.second, alt_mid = s.alternate.second;
  // Tolerate one rounding of atan2 at the ends of the middle range.
  const T half_pi_low = kHalfPi<T> * (T(1) - 2 * std::numeric_limits<T>::epsilon());
  if (conv.is_proper()) {
    GIMBAL_FUZZ_CHECK(mid >= 0 && mid <= kPi<T>, "%s %s: middle %.17g outside [0, pi]", name,
                      cname.c_str(), static_cast<double>(mid));
    GIMBAL_FUZZ_CHECK(s.gimbal_lock || alt_mid <= 0 || alt_mid == kPi<T>,
                      "%s %s: alternate middle %.17g outside [-pi, 0]", name, cname.c_str(),
                      static_cast<double>(alt_mid));
  } else {
    GIMBAL_FUZZ_CHECK(std::abs(mid) <= kHalfPi<T>, "%s %s: middle %.17g outside [-pi/2, pi/2]",
                      name, cname.c_str(), static_cast<double>(mid));
    GIMBAL_FUZZ_CHECK(s.gimbal_lock || std::abs(alt_mid) >= half_pi_low,
                      "%s %s: alternate middle %.17g inside (-pi/2, pi/2)", name, cname.c_str(),
                      static_cast<double>(alt_mid));
  }
  GIMBAL_FUZZ_CHECK(std::isfinite(s.lock_distance) && s.lock_distance >= 0,
                    "%s %s: lock_distance %g", name, cname.c_str(),
                    static_cast<double>(s.lock_distance));
  GIMBAL_FUZZ_CHECK(s.gimbal_lock == (s.lock_distance <= opt.lock_tolerance),
                    "%s %s: gimbal_lock %d but lock_distance %g", name, cname.c_str(),
                    int(s.gimbal_lock), static_cast<double>(s.lock_distance));
  if (s.gimbal_lock) {
    GIMBAL_FUZZ_CHECK(s.determined != LockCombination::none, "%s %s: lock without combination",
                      name, cname.c_str());
    // Member by member, bit for bit (-0 is not 0 here): a memcmp of the whole struct would
    // also compare the padding after the convention, which a copy need not preserve.
    const auto bits_equal = [](T x, T y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    GIMBAL_FUZZ_CHECK(s.angles.convention == s.alternate.convention &&
                          bits_equal(s.angles.first, s.alternate.first) &&
                          bits_equal(s.angles.second, s.alternate.second) &&
                          bits_equal(s.angles.third, s.alternate.third),
                      "%s %s: at lock the alternate differs", name, cname.c_str());
    const T zero = split == LockSplit::third_zero ? s.angles.third : s.angles.first;
    GIMBAL_FUZZ_CHECK(zero == 0, "%s %s: split angle %g not 0", name, cname.c_str(),
                      static_cast<double>(zero));
    GIMBAL_FUZZ_CHECK(in_canonical_outer(s.determined_angle), "%s %s: determined angle %g", name,
                      cname.c_str(), static_cast<double>(s.determined_angle));
  } else {
    GIMBAL_FUZZ_CHECK(s.determined == LockCombination::none && s.determined_angle == 0,
                      "%s %s: combination reported without lock", name, cname.c_str());
  }
  const LD e1 = frobenius(to_matrix(widen(s.angles)), M);
  const LD e2 = frobenius(to_matrix(widen(s.alternate)), M);
  if (!(e1 <= tol_rt && e2 <= tol_rt)) print_matrix(M);
  GIMBAL_FUZZ_CHECK(e1 <= tol_rt && e2 <= tol_rt,
                    "%s %s split %d: round trip %.3Lg / %.3Lg > %.3Lg (lock %d)", name,
                    cname.c_str(), int(split), e1, e2, tol_rt, int(s.gimbal_lock));
}

template <class T>
void check_nearest(const Mat3<T>& M) {
  T biggest = 0;
  for (T v : M.m) biggest = std::fmax(biggest, std::abs(v));
  const int range = sizeof(T) >= 8 ? 400 : 40;
  if (!(biggest <= std::ldexp(T(1), range) && biggest >= std::ldexp(T(1), -range))) return;
  const Mat3<T> N = nearest_rotation(M);
  const Exact x = exact_check(widen(N));
  const LD eps = std::numeric_limits<T>::epsilon();
  if (!(x.orthogonality <= kMatrixOfUnitQuaternion * eps &&
        std::abs(x.det - 1) <= kMatrixOfUnitQuaternion * eps))
    print_matrix(M);
  GIMBAL_FUZZ_CHECK(x.orthogonality <= kMatrixOfUnitQuaternion * eps &&
                        std::abs(x.det - 1) <= kMatrixOfUnitQuaternion * eps,
                    "%s nearest_rotation: |N^T N - I| = %.3Lg, det = %.17Lg", type_name<T>(),
                    x.orthogonality, x.det);
  // Nearest: no farther from M than two other rotations, up to the rounding of N.
  const LD d = frobenius(widen(N), M);
  LD norm_m = 0;
  for (T v : M.m) norm_m += static_cast<LD>(v) * v;
  const LD slack = 64 * eps * (1 + std::sqrt(norm_m));
  const LD d_identity = frobenius(widen(Mat3<T>::identity()), M);
  const LD d_shepperd = frobenius(widen(to_matrix(to_quaternion(M))), M);
  if (!(d <= d_identity + slack && d <= d_shepperd + slack)) print_matrix(M);
  GIMBAL_FUZZ_CHECK(d <= d_identity + slack && d <= d_shepperd + slack,
                    "%s nearest_rotation: distance %.17Lg, identity %.17Lg, shepperd %.17Lg",
                    type_name<T>(), d, d_identity, d_shepperd);
}

template <class T>
void check(const Mat3<T>& M) {
  const char* name = type_name<T>();
  bool finite = true;
  for (T v : M.m) finite = finite && std::isfinite(v);

  // Entry points that must never misbehave, whatever the input (ASan/UBSan watch them).
  for (const Convention& c : all_conventions()) (void)to_euler(M, c);
  (void)to_axis_angle(M);
  (void)to_rotation_vector(M).vector();
  (void)orthonormalize(M);

  const RotationCheck<T> chk = is_rotation(M);
  GIMBAL_FUZZ_CHECK(chk.reason() != nullptr && chk.reason()[0] != '\0', "%s: empty reason", name);
  GIMBAL_FUZZ_CHECK(static_cast<bool>(chk) == (chk.defect == RotationDefect::none), "%s: bool",
                    name);
  GIMBAL_FUZZ_CHECK((chk.defect == RotationDefect::non_finite) == !finite,
                    "%s: defect %d but finite = %d", name, int(chk.defect), int(finite));
  if (!finite) return;

  check_nearest(M);

  const Exact x = exact_check(widen(M));
  const LD eps = std::numeric_limits<T>::epsilon();
  const LD tol = kRotationTolerance<T>;
  // Rounding of the T computation of M^T M and det M: a few eps of the column norms.
  const LD slack = 16 * eps * (1 + x.max_col2 * std::sqrt(x.max_col2));
  if (std::isfinite(chk.orthogonality_error))
    GIMBAL_FUZZ_CHECK(std::abs(chk.orthogonality_error - x.orthogonality) <= slack,
                      "%s: orthogonality error %.17Lg, exact %.17Lg", name,
                      static_cast<LD>(chk.orthogonality_error), x.orthogonality);
  else
    GIMBAL_FUZZ_CHECK(chk.defect == RotationDefect::not_orthogonal,
                      "%s: overflowing M^T M accepted", name);
  switch (chk.defect) {
    case RotationDefect::none:
      GIMBAL_FUZZ_CHECK(x.orthogonality <= tol + slack && std::abs(x.det - 1) <= tol + slack,
                        "%s: accepted, exact |M^T M - I| %.3Lg, det %.17Lg", name, x.orthogonality,
                        x.det);
      break;
    case RotationDefect::not_orthogonal:
      GIMBAL_FUZZ_CHECK(x.orthogonality >= tol - slack, "%s: not_orthogonal, exact %.3Lg", name,
                        x.orthogonality);
      break;
    case RotationDefect::reflection:
      GIMBAL_FUZZ_CHECK(x.orthogonality <= tol + slack && std::abs(x.det - 1) >= tol - slack,
                        "%s: reflection, exact |M^T M - I| %.3Lg, det %.17Lg", name,
                        x.orthogonality, x.det);
      break;
    default:
      GIMBAL_FUZZ_CHECK(false, "%s: finite matrix reported non_finite", name);
  }
  if (!chk) return;

  const LD orth = std::fmax(x.orthogonality, static_cast<LD>(chk.orthogonality_error));
  const LD tol_rt = kRoundtrip<T> + kOrthogonalityGain * orth;
  for (const Convention& c : all_conventions()) {
    check_euler(M, c, LockSplit::third_zero, tol_rt);
    check_euler(M, c, LockSplit::first_zero, tol_rt);
  }

  const Quaternion<T> q = to_quaternion(M);
  const auto w = q.to_wxyz();
  for (T v : w)
    GIMBAL_FUZZ_CHECK(std::isfinite(v), "%s to_quaternion: component %g", name, double(v));
  const LD n2 = static_cast<LD>(w[0]) * w[0] + static_cast<LD>(w[1]) * w[1] +
                static_cast<LD>(w[2]) * w[2] + static_cast<LD>(w[3]) * w[3];
  GIMBAL_FUZZ_CHECK(std::abs(n2 - 1) <= 8 * eps, "%s to_quaternion: |q|^2 - 1 = %.3Lg", name,
                    n2 - 1);
  GIMBAL_FUZZ_CHECK(w[0] >= 0, "%s to_quaternion: w = %g < 0", name, double(w[0]));
  const auto ql = Quaternion<LD>::from_wxyz(w[0], w[1], w[2], w[3]);
  const LD eq = frobenius(to_matrix(ql), M);
  if (!(eq <= tol_rt)) print_matrix(M);
  GIMBAL_FUZZ_CHECK(eq <= tol_rt, "%s to_quaternion: round trip %.3Lg > %.3Lg", name, eq, tol_rt);

  // Through the quaternion: one more rounded conversion, so twice the budget.
  const LD tol_q = 2 * kRoundtrip<T> + 2 * kOrthogonalityGain * orth;
  for (const Convention& c : {Convention::zyx_intrinsic(), Convention::parse("zxz").value()}) {
    const EulerSolution<T> s = to_euler(q, c);
    const LD e = frobenius(to_matrix(widen(s.angles)), M);
    GIMBAL_FUZZ_CHECK(e <= tol_q, "%s to_euler(q) %s: round trip %.3Lg > %.3Lg", name,
                      c.name().c_str(), e, tol_q);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int mode = data[0] % 5;
  check(build<double>(mode, data + 1, size - 1));
  check(build<float>(mode, data + 1, size - 1));
  return 0;
}
