#pragma once
// Many rotations at once: flat arrays in, flat arrays out, SIMD with runtime CPU dispatch.
// The scalar functions in gimbal/convert/ are the reference; every result here stays within
// kBatchUlpBudget ulp of them and takes the same gimbal-lock decision (docs/batch.md).
//
// Layouts (all row-major, contiguous, any alignment):
//   matrices    n x 9  (r11 r12 r13 r21 ... r33 per rotation)
//   angles      n x 3  (in the order of the convention's letters, radians)
//   quaternions n x 4  (QuatOrder says wxyz or xyzw)
// Output may alias input when its element is no larger than the input's (matrix -> euler,
// matrix -> quat, quat -> euler): each block is read in full before it is written, and
// overlapping arrays run on one thread.
// An element with a NaN or Inf among its inputs gets NaN in all its outputs (lock flag 0);
// other elements are unaffected. Every function returns how many elements have a NaN or Inf
// among their outputs: 0 means the whole output is finite, so a caller that must reject bad
// input can test that instead of scanning either array. Non-finite input always counts; finite
// input only when its entries are so large that the arithmetic overflows (no rotation's are),
// or, with unit_tolerance, a quaternion that is not unit. Threads split the array on 64-element
// boundaries, so results are bit-identical for every thread count. Continuity mode runs the scalar
// chain on one thread.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/core/convention.hpp"

namespace gimbal::batch {

/// Batch results are within this many ulp of the scalar reference (per output element,
/// angles compared with wrap-around at +-pi).
inline constexpr int kBatchUlpBudget = 4;

enum class QuatOrder : std::uint8_t { wxyz, xyzw };

struct EulerBatchOptions {
  LockSplit split = LockSplit::third_zero;
  /// Negative means the scalar default, kLockTolerance<T>.
  double lock_tolerance = -1;
  /// Write the alternate solution instead of the primary one.
  bool alternate = false;
  /// Element i is the solution nearest to element i-1's output (to_euler_nearest); element 0
  /// is the primary solution, or nearest to `*previous` when given. Runs on one thread.
  bool continuous = false;
  const double* previous = nullptr;  ///< 3 angles, optional seed for the continuity mode
  /// Optional n flags: 1 where the element is at gimbal lock, else 0.
  std::uint8_t* lock_flags = nullptr;
  /// Worker threads over contiguous chunks; results do not depend on the count.
  unsigned threads = 1;
  /// quat_to_euler only, when >= 0: an element whose | |q|^2 - 1 | exceeds this gives NaN,
  /// like one with a non-finite component, and is counted in the returned number, so a caller
  /// that must reject or normalise non-unit quaternions can validate a batch by that count
  /// instead of a pass over the input. (quat_to_matrix takes the same as a parameter.)
  double unit_tolerance = -1;
};

std::size_t matrix_to_euler(const double* matrices, std::size_t n, const Convention& conv,
                            double* angles, const EulerBatchOptions& options = {});
std::size_t matrix_to_euler(const float* matrices, std::size_t n, const Convention& conv,
                            float* angles, const EulerBatchOptions& options = {});

std::size_t euler_to_matrix(const double* angles, std::size_t n, const Convention& conv,
                            double* matrices, unsigned threads = 1);
std::size_t euler_to_matrix(const float* angles, std::size_t n, const Convention& conv,
                            float* matrices, unsigned threads = 1);

std::size_t matrix_to_quat(const double* matrices, std::size_t n, QuatOrder order, double* quats,
                           unsigned threads = 1);
std::size_t matrix_to_quat(const float* matrices, std::size_t n, QuatOrder order, float* quats,
                           unsigned threads = 1);

/// `unit_tolerance`, when >= 0: as EulerBatchOptions::unit_tolerance, an element whose
/// | |q|^2 - 1 | exceeds it gives NaN and is counted.
std::size_t quat_to_matrix(const double* quats, std::size_t n, QuatOrder order, double* matrices,
                           unsigned threads = 1, double unit_tolerance = -1);
std::size_t quat_to_matrix(const float* quats, std::size_t n, QuatOrder order, float* matrices,
                           unsigned threads = 1, double unit_tolerance = -1);

std::size_t quat_to_euler(const double* quats, std::size_t n, QuatOrder order,
                          const Convention& conv, double* angles,
                          const EulerBatchOptions& options = {});
std::size_t quat_to_euler(const float* quats, std::size_t n, QuatOrder order,
                          const Convention& conv, float* angles,
                          const EulerBatchOptions& options = {});

std::size_t euler_to_quat(const double* angles, std::size_t n, const Convention& conv,
                          QuatOrder order, double* quats, unsigned threads = 1);
std::size_t euler_to_quat(const float* angles, std::size_t n, const Convention& conv,
                          QuatOrder order, float* quats, unsigned threads = 1);

/// The SIMD target the batch functions use now ("scalar", "SSE4", "AVX2", "AVX3", ...).
[[nodiscard]] std::string active_target();
/// Every target this build has code for and this CPU can run.
[[nodiscard]] std::vector<std::string> available_targets();
/// Forces one of available_targets() (for tests and benchmarks); "" restores the automatic
/// choice. Returns false, changing nothing, for a name not in the list.
bool force_target(const std::string& name);

}  // namespace gimbal::batch
