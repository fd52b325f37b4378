#pragma once
// Many rotations at once: flat arrays in, flat arrays out, SIMD with runtime CPU dispatch.
// The scalar functions in gimbal/convert/ are the reference; every result here stays within
// kBatchUlpBudget ulp of them and takes the same gimbal-lock decision (docs/batch.md).
//
// Layouts (all row-major, contiguous, any alignment):
//   matrices    n x 9  (r11 r12 r13 r21 ... r33 per rotation)
//   angles      n x 3  (in the order of the convention's letters, radians)
//   quaternions n x 4  (QuaternionOrder says wxyz or xyzw)
// Output may alias input when its element is no larger than the input's (matrix -> euler,
// matrix -> quat, quat -> euler): each block is read in full before it is written, and
// overlapping arrays run on one thread.
// An element with a NaN or Inf among its inputs gets NaN in all its outputs (lock flag 0);
// other elements are unaffected. Every function returns how many elements have a NaN or Inf
// among their outputs: 0 means the whole output is finite, so a caller that must reject bad
// input can test that instead of scanning either array. Non-finite input always counts; finite
// input only when its entries are so large that the arithmetic overflows (no rotation's are),
// or when it fails an input check of the options (unit_tolerance, rotation_tolerance).
// Threads split the array on 64-element boundaries, so results are bit-identical for every
// thread count. Continuity mode runs the scalar chain on one thread.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal::batch {

/// Batch results are within this many ulp of the scalar reference (per output element,
/// angles compared with wrap-around at +-pi).
inline constexpr int kBatchUlpBudget = 4;

/// gimbal::QuaternionOrder (core/quaternion.hpp), under its old name here.
using QuaternionOrder = gimbal::QuaternionOrder;

/// Options of every batch function. An unset optional means the default it names. The input
/// checks apply where the input has their kind and are ignored elsewhere: `unit_tolerance` for
/// quaternion input, `rotation_tolerance` for matrix input.
struct BatchOptions {
  /// Worker threads over contiguous chunks (unset: 1); results do not depend on the count.
  std::optional<unsigned> threads;
  /// Quaternion input: an element with | |q|^2 - 1 | above this gives NaN and is counted
  /// (unset: no check).
  std::optional<double> unit_tolerance;
  /// Matrix input: an element with max |M^T M - I| or |det M - 1| above this, or det M <= 0,
  /// gives NaN and is counted, as is_rotation decides it (unset: no check).
  std::optional<double> rotation_tolerance;
};

/// Options of the conversions to Euler angles: BatchOptions and the fields of to_euler.
struct EulerBatchOptions : BatchOptions {
  /// Which outer angle is 0 at gimbal lock (to_euler's EulerOptions::split).
  LockSplit split = LockSplit::third_zero;
  /// Gimbal lock when h <= this (unset: the scalar default, kLockTolerance<T>).
  std::optional<double> lock_tolerance;
  /// Write the alternate solution instead of the primary one.
  bool alternate = false;
  /// Element i is the solution nearest to element i-1's output (to_euler_nearest), from
  /// `*previous` when given, else from element 0's primary solution; with
  /// `continuity_tolerance` and no `previous` the whole array is a series anchored at its first
  /// element that determines its split (to_euler's solution there, usually element 0), the
  /// elements before it following it backward (gimbal/convert/euler_series.hpp). Runs on one
  /// thread.
  bool continuous = false;
  /// 3 angles, optional seed of the continuity mode.
  const double* previous = nullptr;
  /// Continuity mode: the input tolerance the caller states (ContinuityOptions::tolerance):
  /// every output within it of its input, and within it the split nearest to the neighbour's
  /// near the pole (unset: not stated, the split follows the input's noise estimate alone).
  std::optional<double> continuity_tolerance;
  /// Optional n flags: 1 where the element is at gimbal lock, else 0.
  std::uint8_t* lock_flags = nullptr;
};

/// matrices (n x 9) -> angles (n x 3) in `conv`, as to_euler; returns the non-finite count.
[[nodiscard]] std::size_t matrix_to_euler(const double* matrices, std::size_t n,
                                          const Convention& conv, double* angles,
                                          const EulerBatchOptions& options = {});
[[nodiscard]] std::size_t matrix_to_euler(const float* matrices, std::size_t n,
                                          const Convention& conv, float* angles,
                                          const EulerBatchOptions& options = {});

/// quats (n x 4, `order`) -> angles (n x 3) in `conv`, as to_euler; returns the non-finite count.
[[nodiscard]] std::size_t quaternion_to_euler(const double* quats, std::size_t n,
                                              QuaternionOrder order, const Convention& conv,
                                              double* angles,
                                              const EulerBatchOptions& options = {});
[[nodiscard]] std::size_t quaternion_to_euler(const float* quats, std::size_t n,
                                              QuaternionOrder order, const Convention& conv,
                                              float* angles, const EulerBatchOptions& options = {});

/// angles (n x 3) in `conv` -> matrices (n x 9), as to_matrix; returns the non-finite count.
[[nodiscard]] std::size_t euler_to_matrix(const double* angles, std::size_t n,
                                          const Convention& conv, double* matrices,
                                          const BatchOptions& options = {});
[[nodiscard]] std::size_t euler_to_matrix(const float* angles, std::size_t n,
                                          const Convention& conv, float* matrices,
                                          const BatchOptions& options = {});

/// angles (n x 3) in `conv` -> quats (n x 4, `order`), as to_quaternion; returns the
/// non-finite count.
[[nodiscard]] std::size_t euler_to_quaternion(const double* angles, std::size_t n,
                                              const Convention& conv, QuaternionOrder order,
                                              double* quats, const BatchOptions& options = {});
[[nodiscard]] std::size_t euler_to_quaternion(const float* angles, std::size_t n,
                                              const Convention& conv, QuaternionOrder order,
                                              float* quats, const BatchOptions& options = {});

/// matrices (n x 9) -> quats (n x 4, `order`), as to_quaternion; returns the non-finite count.
[[nodiscard]] std::size_t matrix_to_quaternion(const double* matrices, std::size_t n,
                                               QuaternionOrder order, double* quats,
                                               const BatchOptions& options = {});
[[nodiscard]] std::size_t matrix_to_quaternion(const float* matrices, std::size_t n,
                                               QuaternionOrder order, float* quats,
                                               const BatchOptions& options = {});

/// quats (n x 4, `order`) -> matrices (n x 9), as to_matrix; returns the non-finite count.
[[nodiscard]] std::size_t quaternion_to_matrix(const double* quats, std::size_t n,
                                               QuaternionOrder order, double* matrices,
                                               const BatchOptions& options = {});
[[nodiscard]] std::size_t quaternion_to_matrix(const float* quats, std::size_t n,
                                               QuaternionOrder order, float* matrices,
                                               const BatchOptions& options = {});

/// rotation vectors (n x 3, axis * angle in radians) -> quats (n x 4, `order`), as
/// to_quaternion(RotationVector); canonical sign; returns the non-finite count.
[[nodiscard]] std::size_t rotvec_to_quaternion(const double* rotvecs, std::size_t n,
                                               QuaternionOrder order, double* quats,
                                               const BatchOptions& options = {});
[[nodiscard]] std::size_t rotvec_to_quaternion(const float* rotvecs, std::size_t n,
                                               QuaternionOrder order, float* quats,
                                               const BatchOptions& options = {});

/// quats (n x 4, `order`, any non-zero norm) -> rotation vectors (n x 3, norm in [0, pi]), as
/// to_rotation_vector(Quaternion); returns the non-finite count.
[[nodiscard]] std::size_t quaternion_to_rotvec(const double* quats, std::size_t n,
                                               QuaternionOrder order, double* rotvecs,
                                               const BatchOptions& options = {});
[[nodiscard]] std::size_t quaternion_to_rotvec(const float* quats, std::size_t n,
                                               QuaternionOrder order, float* rotvecs,
                                               const BatchOptions& options = {});

// ---- Rotation operations (kernel_rotation_ops.cpp, kernel_rotvec.cpp; docs/batch.md) ----
// Two-operand functions take each operand with a count: n (one per element) or 1 (the same
// one for every element, a NumPy broadcast). Quaternion input is read as it is (not
// normalised); `unit_tolerance` refuses non-unit quaternions, `rotation_tolerance` non-rotation
// matrices (NaN out, counted), as for the conversions. Each element repeats the scalar
// reference named beside it; every function but geodesic_distance and the means is the scalar's
// arithmetic bit for bit (no transcendental function). Output may alias an input of the same
// layout and count n exactly.

/// Options of apply_quaternions / apply_matrices: BatchOptions and the direction.
struct ApplyOptions : BatchOptions {
  /// Rotate by the inverse (rotate(inverse(q), v), R^T v).
  bool inverse = false;
};

/// out_i = rotate(q_i, v_i) (core/quaternion.hpp), n x 3; quat_count and vector_count are n
/// or 1. Returns the non-finite count.
[[nodiscard]] std::size_t apply_quaternions(const double* quats, std::size_t quat_count,
                                            const double* vectors, std::size_t vector_count,
                                            std::size_t n, QuaternionOrder order, double* out,
                                            const ApplyOptions& options = {});
[[nodiscard]] std::size_t apply_quaternions(const float* quats, std::size_t quat_count,
                                            const float* vectors, std::size_t vector_count,
                                            std::size_t n, QuaternionOrder order, float* out,
                                            const ApplyOptions& options = {});
/// out_i = R_i v_i (or R_i^T v_i), n x 3; matrix_count and vector_count are n or 1.
[[nodiscard]] std::size_t apply_matrices(const double* matrices, std::size_t matrix_count,
                                         const double* vectors, std::size_t vector_count,
                                         std::size_t n, double* out,
                                         const ApplyOptions& options = {});
[[nodiscard]] std::size_t apply_matrices(const float* matrices, std::size_t matrix_count,
                                         const float* vectors, std::size_t vector_count,
                                         std::size_t n, float* out,
                                         const ApplyOptions& options = {});

/// out_i = inverse(q_i).canonical() (the conjugate, canonical sign), n x 4.
[[nodiscard]] std::size_t inverse_quaternions(const double* quats, std::size_t n,
                                              QuaternionOrder order, double* out,
                                              const BatchOptions& options = {});
[[nodiscard]] std::size_t inverse_quaternions(const float* quats, std::size_t n,
                                              QuaternionOrder order, float* out,
                                              const BatchOptions& options = {});
/// out_i = inverse(q_i) (ops/compose.hpp: the conjugate, w's sign kept, as SciPy's
/// Rotation.inv), n x 4: x, y, z negated, bit for bit.
[[nodiscard]] std::size_t conjugate_quaternions(const double* quats, std::size_t n,
                                                QuaternionOrder order, double* out,
                                                const BatchOptions& options = {});
[[nodiscard]] std::size_t conjugate_quaternions(const float* quats, std::size_t n,
                                                QuaternionOrder order, float* out,
                                                const BatchOptions& options = {});
/// out_i = q_i, n x 4, bit for bit, at the streaming floor: conjugate_quaternions' loop without
/// the signs (two prefetched input streams, non-temporal stores above 4 MiB; faster than a
/// memcpy of the same bytes, docs/batch.md). unit_tolerance is not read.
[[nodiscard]] std::size_t copy_quaternions(const double* quats, std::size_t n, double* out,
                                           const BatchOptions& options = {});
[[nodiscard]] std::size_t copy_quaternions(const float* quats, std::size_t n, float* out,
                                           const BatchOptions& options = {});
/// out_i = R_i^T, n x 9.
[[nodiscard]] std::size_t inverse_matrices(const double* matrices, std::size_t n, double* out,
                                           const BatchOptions& options = {});
[[nodiscard]] std::size_t inverse_matrices(const float* matrices, std::size_t n, float* out,
                                           const BatchOptions& options = {});

/// out_i = compose(a_i, b_i).canonical() (Hamilton product a_i b_i, ops/compose.hpp), n x 4;
/// a_count and b_count are n or 1.
[[nodiscard]] std::size_t compose_quaternions(const double* a, std::size_t a_count, const double* b,
                                              std::size_t b_count, std::size_t n,
                                              QuaternionOrder order, double* out,
                                              const BatchOptions& options = {});
[[nodiscard]] std::size_t compose_quaternions(const float* a, std::size_t a_count, const float* b,
                                              std::size_t b_count, std::size_t n,
                                              QuaternionOrder order, float* out,
                                              const BatchOptions& options = {});
/// out_i = a_i b_i (matrix product), n x 9; a_count and b_count are n or 1.
[[nodiscard]] std::size_t compose_matrices(const double* a, std::size_t a_count, const double* b,
                                           std::size_t b_count, std::size_t n, double* out,
                                           const BatchOptions& options = {});
[[nodiscard]] std::size_t compose_matrices(const float* a, std::size_t a_count, const float* b,
                                           std::size_t b_count, std::size_t n, float* out,
                                           const BatchOptions& options = {});

/// out_i = geodesic_distance(a_i, b_i) (ops/distance.hpp: 2 atan2(|v|, |w|) of a_i^* b_i), n
/// angles in [0, pi]; a_count and b_count are n or 1. Within kBatchUlpBudget ulp of the scalar.
[[nodiscard]] std::size_t geodesic_distance_quaternions(const double* a, std::size_t a_count,
                                                        const double* b, std::size_t b_count,
                                                        std::size_t n, QuaternionOrder order,
                                                        double* out,
                                                        const BatchOptions& options = {});
[[nodiscard]] std::size_t geodesic_distance_quaternions(const float* a, std::size_t a_count,
                                                        const float* b, std::size_t b_count,
                                                        std::size_t n, QuaternionOrder order,
                                                        float* out,
                                                        const BatchOptions& options = {});

/// rotation vectors (n x 3) -> matrices (n x 9), as to_matrix(RotationVector) (through the
/// quaternion, in registers): rotvec_to_quaternion then quaternion_to_matrix, bit for bit.
[[nodiscard]] std::size_t rotvec_to_matrix(const double* rotvecs, std::size_t n, double* matrices,
                                           const BatchOptions& options = {});
[[nodiscard]] std::size_t rotvec_to_matrix(const float* rotvecs, std::size_t n, float* matrices,
                                           const BatchOptions& options = {});
/// matrices (n x 9) -> rotation vectors (n x 3), as to_rotation_vector(Mat3): matrix_to_quaternion
/// then quaternion_to_rotvec, in registers. In place allowed.
[[nodiscard]] std::size_t matrix_to_rotvec(const double* matrices, std::size_t n, double* rotvecs,
                                           const BatchOptions& options = {});
[[nodiscard]] std::size_t matrix_to_rotvec(const float* matrices, std::size_t n, float* rotvecs,
                                           const BatchOptions& options = {});

/// axes (n x 3, any non-zero finite length) and angles (n, radians) -> quats (n x 4, `order`),
/// as to_quaternion(AxisAngle), canonical sign; axis_count and angle_count are n or 1. A zero
/// axis gives NaN x, y, z (as the scalar) and counts.
[[nodiscard]] std::size_t axis_angle_to_quaternion(const double* axes, std::size_t axis_count,
                                                   const double* angles, std::size_t angle_count,
                                                   std::size_t n, QuaternionOrder order,
                                                   double* quats, const BatchOptions& options = {});
[[nodiscard]] std::size_t axis_angle_to_quaternion(const float* axes, std::size_t axis_count,
                                                   const float* angles, std::size_t angle_count,
                                                   std::size_t n, QuaternionOrder order,
                                                   float* quats, const BatchOptions& options = {});
/// The same -> matrices (n x 9), as to_matrix(AxisAngle) (through the quaternion, in registers).
[[nodiscard]] std::size_t axis_angle_to_matrix(const double* axes, std::size_t axis_count,
                                               const double* angles, std::size_t angle_count,
                                               std::size_t n, double* matrices,
                                               const BatchOptions& options = {});
[[nodiscard]] std::size_t axis_angle_to_matrix(const float* axes, std::size_t axis_count,
                                               const float* angles, std::size_t angle_count,
                                               std::size_t n, float* matrices,
                                               const BatchOptions& options = {});

/// quats (n x 4, `order`, any non-zero norm) -> unit axes (n x 3) and angles (n, in [0, pi]),
/// as to_axis_angle(Quaternion) (the identity: axis +x, angle 0); returns the non-finite count.
[[nodiscard]] std::size_t quaternion_to_axis_angle(const double* quats, std::size_t n,
                                                   QuaternionOrder order, double* axes,
                                                   double* angles,
                                                   const BatchOptions& options = {});
[[nodiscard]] std::size_t quaternion_to_axis_angle(const float* quats, std::size_t n,
                                                   QuaternionOrder order, float* axes,
                                                   float* angles, const BatchOptions& options = {});
/// matrices (n x 9) -> axes and angles, as to_axis_angle(Mat3), through the batch
/// matrix_to_quaternion in registers.
[[nodiscard]] std::size_t matrix_to_axis_angle(const double* matrices, std::size_t n, double* axes,
                                               double* angles, const BatchOptions& options = {});
[[nodiscard]] std::size_t matrix_to_axis_angle(const float* matrices, std::size_t n, float* axes,
                                               float* angles, const BatchOptions& options = {});

/// The weighted chordal L2 mean of n unit quaternions (SciPy's Rotation.mean, Markley et al.):
/// the dominant eigenvector of K = sum_i w_i q_i q_i^T, canonical sign, written to out[0..4) in
/// `order`. K is summed in double (float input too) in vector lanes over fixed blocks of 1024
/// elements, the block sums in long double, so the result does not depend on the thread count;
/// the 4x4 eigenproblem is solved once. `weights`: n numbers, or null for all 1. Returns how
/// many elements were refused (a non-finite component, a weight that is negative or not
/// finite, or a failed unit_tolerance check); out is NaN when that is not 0, when n == 0 or
/// when the weights sum to 0.
[[nodiscard]] std::size_t mean_quaternions(const double* quats, std::size_t n,
                                           QuaternionOrder order, const double* weights,
                                           double* out, const BatchOptions& options = {});
[[nodiscard]] std::size_t mean_quaternions(const float* quats, std::size_t n, QuaternionOrder order,
                                           const float* weights, float* out,
                                           const BatchOptions& options = {});
/// The weighted chordal L2 mean of n rotation matrices: nearest_rotation(sum_i w_i R_i / sum_i
/// w_i) (convert/rotation_check.hpp, the 4x4 eigenproblem once), the sum as in
/// mean_quaternions; out[0..9) row-major. rotation_tolerance refuses as elsewhere; the count and
/// NaN output as mean_quaternions.
[[nodiscard]] std::size_t mean_matrices(const double* matrices, std::size_t n,
                                        const double* weights, double* out,
                                        const BatchOptions& options = {});
[[nodiscard]] std::size_t mean_matrices(const float* matrices, std::size_t n, const float* weights,
                                        float* out, const BatchOptions& options = {});

/// The SIMD target the batch functions use now ("scalar", "SSE4", "AVX2", "AVX3", ...).
[[nodiscard]] std::string active_target();
/// Every target this build has code for and this CPU can run.
[[nodiscard]] std::vector<std::string> available_targets();
/// Forces one of available_targets() (for tests and benchmarks); "" restores the automatic
/// choice. Returns false, changing nothing, for a name not in the list.
[[nodiscard]] bool force_target(const std::string& name);

}  // namespace gimbal::batch
