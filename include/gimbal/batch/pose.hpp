#pragma once
// Many poses at once: flat arrays of 4x4 row-major rigid transforms [R t; 0 0 0 1] (16
// numbers each) and of 3-vectors, in and out. The scalar functions of gimbal/core/pose.hpp are
// the reference: each element is the same arithmetic (R x + t, products of the blocks), on
// the SIMD target the CPU has (src/batch/kernel_pose.cpp) and bit for bit the scalar loop's;
// memory-bound, so they run at about the speed of reading the input and writing the output
// once (docs/benchmarks.md, "Poses"). Without a check the poses are taken as rigid transforms
// (gimbal/convert/pose_matrix4.hpp's check_matrix4 tells); the bottom row is not read, and
// written as 0 0 0 1.
// BatchOptions::rotation_tolerance checks every input pose in the same pass: a pose whose
// rotation block fails it as a matrix does (is_rotation, det > 0), whose translation is not
// finite or whose bottom row differs from 0 0 0 1 by more than it gives NaN for its element's
// outputs (counted); a broadcast pose is checked once. unit_tolerance is not read.
// Like gimbal/batch/batch.hpp: any alignment; `out` may alias the input of the same layout
// (points -> points, poses -> poses) exactly; every function returns how many elements have a
// NaN or Inf among their outputs; BatchOptions::threads splits the array (results do not depend
// on the count).

#include <cstddef>

#include "gimbal/batch/batch.hpp"

namespace gimbal::batch {

/// out[i] = R p[i] + t for one pose (16 numbers) and n points (n x 3); with `direction`,
/// out[i] = R p[i] (the translation ignored).
[[nodiscard]] std::size_t apply_pose(const double* pose, const double* points, std::size_t n,
                                     double* out, bool direction = false,
                                     const BatchOptions& options = {});
[[nodiscard]] std::size_t apply_pose(const float* pose, const float* points, std::size_t n,
                                     float* out, bool direction = false,
                                     const BatchOptions& options = {});

/// out[i] = R_i p[i] + t_i for n poses (n x 16) and n points (n x 3); `direction` as above.
[[nodiscard]] std::size_t apply_poses(const double* poses, const double* points, std::size_t n,
                                      double* out, bool direction = false,
                                      const BatchOptions& options = {});
[[nodiscard]] std::size_t apply_poses(const float* poses, const float* points, std::size_t n,
                                      float* out, bool direction = false,
                                      const BatchOptions& options = {});

/// out[i] = a[i] * b[i] (b first): n x 16 each; a or b may hold one pose (a_count or b_count
/// = 1) used for every i.
[[nodiscard]] std::size_t compose_poses(const double* a, std::size_t a_count, const double* b,
                                        std::size_t b_count, std::size_t n, double* out,
                                        const BatchOptions& options = {});
[[nodiscard]] std::size_t compose_poses(const float* a, std::size_t a_count, const float* b,
                                        std::size_t b_count, std::size_t n, float* out,
                                        const BatchOptions& options = {});

/// out[i] = [R^T, -R^T t] of poses[i] (n x 16).
[[nodiscard]] std::size_t inverse_poses(const double* poses, std::size_t n, double* out,
                                        const BatchOptions& options = {});
[[nodiscard]] std::size_t inverse_poses(const float* poses, std::size_t n, float* out,
                                        const BatchOptions& options = {});

/// n translations (n x 3, or null for zero translations) and unit quaternions (n x 4 in
/// `order`) -> n poses (n x 16): [R(q) t; 0 0 0 1], R(q) as gimbal::to_matrix(Quaternion).
/// BatchOptions::unit_tolerance refuses a quaternion as batch.hpp's functions do (NaN outputs,
/// counted); without it a non-unit q gives (1 - s^2) I + s^2 R(u) as to_matrix does.
[[nodiscard]] std::size_t poses_from_quaternions(const double* translations, const double* quats,
                                                 std::size_t n, QuaternionOrder order, double* out,
                                                 const BatchOptions& options = {});
[[nodiscard]] std::size_t poses_from_quaternions(const float* translations, const float* quats,
                                                 std::size_t n, QuaternionOrder order, float* out,
                                                 const BatchOptions& options = {});

/// The weighted mean of n poses (n x 16) -> one pose (16 numbers): the rotation is the chordal
/// L2 mean of the rotation blocks, nearest_rotation(sum_i w_i R_i / sum_i w_i), as
/// mean_matrices (the same rotation as mean_quaternions of their quaternions: the chordal L2
/// mean, docs/references.md [27]); the translation is
/// sum_i w_i t_i / sum_i w_i. Sums as mean_quaternions (double, fixed blocks, long double
/// across blocks: the same result for any thread count). `weights`: n numbers, or null for all
/// 1. Returns how many poses were refused (a non-finite entry, a weight that is negative or not
/// finite, or a pose the rotation_tolerance check refuses); out is NaN when that is not 0, when
/// n == 0 or when the weights sum to 0.
[[nodiscard]] std::size_t mean_poses(const double* poses, std::size_t n, const double* weights,
                                     double* out, const BatchOptions& options = {});
[[nodiscard]] std::size_t mean_poses(const float* poses, std::size_t n, const float* weights,
                                     float* out, const BatchOptions& options = {});

/// n translations (n x 3) and rotation matrices (n x 9) -> n poses (n x 16).
[[nodiscard]] std::size_t poses_from_matrices(const double* translations, const double* matrices,
                                              std::size_t n, double* out,
                                              const BatchOptions& options = {});
[[nodiscard]] std::size_t poses_from_matrices(const float* translations, const float* matrices,
                                              std::size_t n, float* out,
                                              const BatchOptions& options = {});

}  // namespace gimbal::batch
