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

/// The SIMD target the batch functions use now ("scalar", "SSE4", "AVX2", "AVX3", ...).
[[nodiscard]] std::string active_target();
/// Every target this build has code for and this CPU can run.
[[nodiscard]] std::vector<std::string> available_targets();
/// Forces one of available_targets() (for tests and benchmarks); "" restores the automatic
/// choice. Returns false, changing nothing, for a name not in the list.
[[nodiscard]] bool force_target(const std::string& name);

}  // namespace gimbal::batch
