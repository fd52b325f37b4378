#pragma once
// The pose representations (POSE) the CLI reads and writes: a 4x4 matrix, a translation with
// any rotation REP, a unit dual quaternion, a twist (docs/cli.md, "Poses"; docs/poses.md).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gimbal/gimbal.hpp"
#include "rep.hpp"

namespace gimbal::cli {

enum class PoseKind { matrix4, translation_rotation, dualquat, twist };

/// A parsed POSE: matrix4, pose:xyz+REP (REP a rotation REP: quat, quat:xyzw, euler:SEQ,
/// rotvec, axisangle, matrix), dualquat (or dualquat:xyzw), twist (or twist:v_omega).
struct PoseRep {
  PoseKind kind = PoseKind::matrix4;
  Rep rotation;                                   ///< translation_rotation: the rotation part
  QuaternionOrder order = QuaternionOrder::wxyz;  ///< dualquat: each part's order
  TwistOrder twist_order = TwistOrder::omega_v;   ///< twist
  std::string spelling;
};

/// Whether `text` names a pose representation (so that convert and friends take the pose
/// path), valid or not: matrix4, pose:..., dualquat..., twist...
[[nodiscard]] bool looks_like_pose_rep(std::string_view text) noexcept;

/// Parses a POSE; nothing for an unknown one (pose_rep_help() lists the valid ones).
[[nodiscard]] std::optional<PoseRep> parse_pose_rep(std::string_view text);

/// Numbers in a row of this POSE: 16, 3 + the rotation's, 8, 6. matrix4 also accepts 12 (the
/// top three rows); accepts_count says which counts a row may have.
[[nodiscard]] std::size_t pose_value_count(const PoseRep& rep) noexcept;
[[nodiscard]] bool accepts_count(const PoseRep& rep, std::size_t n) noexcept;

/// "m11 m12 m13 m14 ... m44", "x y z w qx qy qz", ...
[[nodiscard]] std::string pose_value_names(const PoseRep& rep);
/// Column names of csv output: m11..m44, tx,ty,tz then the rotation's names, ...
[[nodiscard]] std::vector<std::string> pose_output_names(const PoseRep& rep, bool degrees);

[[nodiscard]] std::string pose_rep_help();

/// Turns `n` numbers of `rep` into a pose under the input tolerance policy: the rotation part
/// as read_rotation reads it; a 4x4 matrix's bottom row 0 0 0 1 within the tolerance (the entry
/// is named otherwise); a dual quaternion's real part unit within the tolerance and its parts
/// orthogonal. False with problem.message set when the row is rejected.
[[nodiscard]] bool read_pose(const PoseRep& rep, const double* values, std::size_t n,
                             const InputOptions& options, Posed& out, InputProblem& problem);

/// The numbers of `rep` for `pose` (angles in degrees when `degrees`); returns how many.
std::size_t pose_output_values(const PoseRep& rep, const Posed& pose, bool degrees,
                               const EulerOutputOptions& euler, double* out);

}  // namespace gimbal::cli
