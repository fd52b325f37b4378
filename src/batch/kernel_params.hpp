#pragma once
// Parameters the SIMD kernels share with the scalar reference loop, and the kernel table the
// dispatcher fills per target. Internal to src/batch.

#include <cstddef>
#include <cstdint>

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/core/convention.hpp"

namespace gimbal::batch::detail {

/// Rotations per work item: chunk boundaries (threads) are multiples of this, so every element
/// takes the same path (SIMD or scalar tail) whatever the thread count. A multiple of every
/// vector width (2, 4, 8 doubles; 4, 8, 16 floats).
inline constexpr std::size_t kBlock = 64;

/// Canonical entries of M = Q R Q^T the matrix -> Euler solver reads, in this order.
enum CanonicalEntry : int { kM00, kM02, kM10, kM11, kM12, kM20, kM21, kM22, kNumCanonical };
inline constexpr int kCanonicalRow[kNumCanonical] = {0, 0, 1, 1, 1, 2, 2, 2};
inline constexpr int kCanonicalCol[kNumCanonical] = {0, 2, 0, 1, 2, 0, 1, 2};

/// The input checks of BatchOptions in the working type; a check is off when its optional is
/// unset. Shared by the kernels and the scalar tail, so both refuse the same elements.
template <class T>
struct InputChecks {
  bool unit = false;  ///< quaternion input: NaN where | |q|^2 - 1 | > unit_tolerance
  T unit_tolerance = 0;
  bool rotation = false;     ///< matrix input: NaN where is_rotation(M, rotation_tolerance) fails
  T rotation_tolerance = 0;  ///< or det M <= 0
};

template <class T>
[[nodiscard]] InputChecks<T> make_input_checks(const BatchOptions& o) {
  InputChecks<T> c;
  c.unit = o.unit_tolerance.has_value();
  c.unit_tolerance = static_cast<T>(o.unit_tolerance.value_or(0));
  c.rotation = o.rotation_tolerance.has_value();
  c.rotation_tolerance = static_cast<T>(o.rotation_tolerance.value_or(0));
  return c;
}

/// Everything about a convention and the options that is uniform across lanes: which entry of
/// R (row-major index) and which sign each canonical entry takes, as in to_euler().
template <class T>
struct EulerParams {
  int index[kNumCanonical];  ///< row-major index into R of canonical entry e
  T sign[kNumCanonical];     ///< q[r] * q[s] for that entry (+-1)
  bool proper;               ///< canonical Rx Ry Rx (else Rx Ry Rz)
  bool reversed;             ///< extrinsic: output (c, b, a) instead of (a, b, c)
  bool first_zero;           ///< at lock, canonical a = 0 (else c = 0)
  bool alternate;            ///< write the alternate solution where not locked
  InputChecks<T> checks;     ///< the input checks of the options
  T middle_sign;             ///< sign applied to the canonical middle angle
  T tolerance;               ///< lock when h <= tolerance
};

/// The per-convention set-up of gimbal::to_euler, from the same detail::canonical_frame.
template <class T>
[[nodiscard]] EulerParams<T> make_euler_params(const Convention& conv, const EulerBatchOptions& o) {
  const gimbal::detail::CanonicalFrame f = gimbal::detail::canonical_frame(conv, o.split);
  EulerParams<T> out{};
  for (int e = 0; e < kNumCanonical; ++e) {
    const int r = kCanonicalRow[e], s = kCanonicalCol[e];
    out.index[e] = 3 * f.p[r] + f.p[s];
    out.sign[e] = T(f.q[r] * f.q[s]);
  }
  out.proper = f.proper;
  out.reversed = f.reversed;
  out.first_zero = f.first_zero;
  out.alternate = o.alternate;
  out.checks = make_input_checks<T>(o);
  out.middle_sign = T(f.middle_sign);
  out.tolerance = o.lock_tolerance ? static_cast<T>(*o.lock_tolerance) : kLockTolerance<T>;
  return out;
}

/// Euler -> matrix / quaternion: the three axes (0, 1, 2 = x, y, z) and the frame.
struct AxisParams {
  int axis[3];
  bool intrinsic;
};

[[nodiscard]] inline AxisParams make_axis_params(const Convention& conv) {
  return {{index(conv.axes[0]), index(conv.axes[1]), index(conv.axes[2])}, conv.is_intrinsic()};
}

/// What a kernel call did: the first `done` elements (the largest multiple of its vector width
/// not above n), of which `nonfinite` got a NaN or Inf among their outputs.
struct KernelCount {
  std::size_t done = 0;
  std::size_t nonfinite = 0;
};

/// One target's kernels for one scalar type. Each processes elements [0, done) and returns
/// KernelCount; the caller finishes the tail with the scalar reference. A null entry means
/// "no kernel: scalar for all of it".
template <class T>
struct TypedKernels {
  KernelCount (*matrix_to_euler)(const T* m, std::size_t n, const EulerParams<T>& p, T* angles,
                                 std::uint8_t* flags) = nullptr;
  KernelCount (*quaternion_to_euler)(const T* q, std::size_t n, bool xyzw, const EulerParams<T>& p,
                                     T* angles, std::uint8_t* flags) = nullptr;
  KernelCount (*euler_to_matrix)(const T* angles, std::size_t n, const AxisParams& p,
                                 T* m) = nullptr;
  KernelCount (*euler_to_quaternion)(const T* angles, std::size_t n, const AxisParams& p, bool xyzw,
                                     T* q) = nullptr;
  KernelCount (*matrix_to_quaternion)(const T* m, std::size_t n, bool xyzw, const InputChecks<T>& c,
                                      T* q) = nullptr;
  KernelCount (*quaternion_to_matrix)(const T* q, std::size_t n, bool xyzw, const InputChecks<T>& c,
                                      T* m) = nullptr;
  /// One pose (16 numbers, row-major) applied to n points (n x 3): o = R p + t (t = 0 for a
  /// direction), the arithmetic of core/pose.hpp lane by lane (kernel_pose.cpp).
  KernelCount (*apply_pose)(const T* pose, const T* points, std::size_t n, bool direction,
                            T* out) = nullptr;
  /// n poses (n x 16): applied to n points, inverted, composed (a or b one pose when a_one /
  /// b_one), as the scalar loops of pose.cpp; with c.rotation a pose that is not rigid within
  /// c.rotation_tolerance gives NaN (kernel_pose.cpp, RigidMask).
  KernelCount (*apply_poses)(const T* poses, const T* points, std::size_t n, bool direction,
                             const InputChecks<T>& c, T* out) = nullptr;
  KernelCount (*inverse_poses)(const T* poses, std::size_t n, const InputChecks<T>& c,
                               T* out) = nullptr;
  KernelCount (*compose_poses)(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                               const InputChecks<T>& c, T* out) = nullptr;
  /// n translations (null: zero) and quaternions -> n poses (n x 16), [R(q) t; 0 0 0 1] as
  /// to_matrix(Quaternion) lane by lane; with c.unit a quaternion that fails gives NaN.
  KernelCount (*poses_from_quaternions)(const T* t, const T* q, std::size_t n, bool xyzw,
                                        const InputChecks<T>& c, T* out) = nullptr;
  /// Adds w_i times entries 0..11 of n poses (n x 16; w = 1 when null) to sums[0..12) (in
  /// double), the weight to sums[12]; counts the poses refused (non-finite entry or weight,
  /// negative weight, the c.rotation check), which add nothing.
  KernelCount (*pose_sums)(const T* poses, const T* w, std::size_t n, const InputChecks<T>& c,
                           double* sums) = nullptr;
  /// Rotation vectors (n x 3) <-> quaternions (n x 4), as convert/axis_angle.hpp
  /// (kernel_rotvec.cpp); these handle non-finite lanes themselves (NaN out, counted).
  KernelCount (*rotvec_to_quaternion)(const T* r, std::size_t n, bool xyzw, T* q) = nullptr;
  KernelCount (*quaternion_to_rotvec)(const T* q, std::size_t n, bool xyzw, const InputChecks<T>& c,
                                      T* r) = nullptr;
  /// Rotation vectors (n x 3) -> matrices (n x 9) and back, fused (kernel_rotvec.cpp).
  KernelCount (*rotvec_to_matrix)(const T* r, std::size_t n, T* m) = nullptr;
  KernelCount (*matrix_to_rotvec)(const T* m, std::size_t n, const InputChecks<T>& c,
                                  T* r) = nullptr;
  /// Axis-angle (n x 3 axes, any non-zero length, and n angles; `one`: broadcast) ->
  /// quaternions (n x 4) or matrices (n x 9), as to_quaternion(AxisAngle) (kernel_rotvec.cpp).
  KernelCount (*axis_angle)(const T* axes, bool axis_one, const T* angles, bool angle_one,
                            std::size_t n, bool matrix, bool xyzw, T* out) = nullptr;
  /// Quaternions (n x 4) or matrices (n x 9) -> axis-angle (n x 3 unit axes, n angles), as
  /// to_axis_angle (kernel_rotvec.cpp).
  KernelCount (*to_axis_angle)(const T* in, std::size_t n, bool matrix, bool xyzw,
                               const InputChecks<T>& c, T* axes, T* angles) = nullptr;
  /// Rotation operations (kernel_rotation_ops.cpp). An operand flagged `one` is a single
  /// element used in every lane (a broadcast), else one per element.
  KernelCount (*apply_quaternion)(const T* q, bool q_one, const T* v, bool v_one, std::size_t n,
                                  bool xyzw, bool inverse, const InputChecks<T>& c,
                                  T* out) = nullptr;
  KernelCount (*apply_matrix)(const T* m, bool m_one, const T* v, bool v_one, std::size_t n,
                              bool inverse, const InputChecks<T>& c, T* out) = nullptr;
  /// The conjugates; with `canonical`, in the canonical sign (Quaternion::canonical).
  KernelCount (*inverse_quaternion)(const T* q, std::size_t n, bool xyzw, bool canonical,
                                    const InputChecks<T>& c, T* out) = nullptr;
  /// Copies (the finite check only).
  KernelCount (*copy_quaternion)(const T* q, std::size_t n, const InputChecks<T>& c,
                                 T* out) = nullptr;
  KernelCount (*inverse_matrix)(const T* m, std::size_t n, const InputChecks<T>& c,
                                T* out) = nullptr;
  KernelCount (*compose_quaternion)(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                                    bool xyzw, const InputChecks<T>& c, T* out) = nullptr;
  KernelCount (*compose_matrix)(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                                const InputChecks<T>& c, T* out) = nullptr;
  KernelCount (*geodesic_quaternion)(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                                     bool xyzw, const InputChecks<T>& c, T* out) = nullptr;
};

struct KernelTable {
  std::int64_t target = 0;  ///< Highway target bit; 0 = scalar
  TypedKernels<double> d;
  TypedKernels<float> f;
  /// Mean accumulation over one block of double quaternions (n x 4) or matrices (n x 9), with
  /// optional weights: adds the lane sums of w q q^T (10 entries: ww wx wy wz xx xy xz yy yz zz)
  /// or of w R (9 entries), then of w, to acc (11 or 10 doubles); `nonfinite` counts the
  /// refused elements (non-finite, bad weight, failed check). kernel_rotation_ops.cpp.
  KernelCount (*quaternion_moments)(const double* q, const double* w, std::size_t n, bool xyzw,
                                    const InputChecks<double>& c, double* acc) = nullptr;
  KernelCount (*matrix_sums)(const double* m, const double* w, std::size_t n,
                             const InputChecks<double>& c, double* acc) = nullptr;
};

template <class T>
[[nodiscard]] const TypedKernels<T>& typed(const KernelTable& t);
template <>
[[nodiscard]] inline const TypedKernels<double>& typed<double>(const KernelTable& t) {
  return t.d;
}
template <>
[[nodiscard]] inline const TypedKernels<float>& typed<float>(const KernelTable& t) {
  return t.f;
}

// Each kernel file fills its entries of the table for one Highway target bit (no-op for a
// target it has no code for).
void fill_euler_kernels(std::int64_t target, KernelTable& table);
void fill_euler_to_matrix_kernels(std::int64_t target, KernelTable& table);
void fill_euler_to_quaternion_kernels(std::int64_t target, KernelTable& table);
void fill_quaternion_kernels(std::int64_t target, KernelTable& table);
void fill_pose_kernels(std::int64_t target, KernelTable& table);
void fill_rotvec_kernels(std::int64_t target, KernelTable& table);
void fill_rotation_ops_kernels(std::int64_t target, KernelTable& table);

/// The table the batch functions use now (forced or automatic); null means scalar.
[[nodiscard]] const KernelTable* current_kernels();

}  // namespace gimbal::batch::detail
