#pragma once
// The representations (REP) the CLI reads and writes, and the conversions between them, all
// through gimbal's public scalar functions (docs/cli.md, "Which library function computes
// what").

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gimbal/gimbal.hpp"

namespace gimbal::cli {

enum class RepKind { matrix, euler, quat_wxyz, quat_xyzw, axisangle, rotvec };

/// A parsed REP argument: matrix, euler:SEQ, quat, quat:xyzw, axisangle, rotvec.
struct Rep {
  RepKind kind = RepKind::matrix;
  Convention convention{};  ///< euler only
  std::string spelling;     ///< as the user wrote it, for messages
  bool preset = false;      ///< euler:rpy, euler:ypr: angles named roll, pitch, yaw
};

/// Parses a REP; nothing for an unknown one (rep_help() lists the valid ones).
[[nodiscard]] std::optional<Rep> parse_rep(std::string_view text);

/// How many numbers a row of this REP has: 9, 3, 4, 4, 4, 3.
[[nodiscard]] std::size_t value_count(RepKind kind) noexcept;

/// "r11 r12 r13 r21 r22 r23 r31 r32 r33", "w x y z", ...
[[nodiscard]] std::string value_names(const Rep& rep);

/// Names of the output columns for a csv header: Tait-Bryan Euler angles by their axis letter
/// (x roll, y pitch, z yaw: "yaw_deg,pitch_deg,roll_deg" for ZYX), proper Euler angles
/// alpha, beta, gamma; r11..r33; qw,qx,qy,qz (or qx,qy,qz,qw); axis_x,axis_y,axis_z,angle;
/// rotvec_x,...; angles with their unit (_deg or _rad).
[[nodiscard]] std::vector<std::string> output_names(const Rep& rep, bool degrees);

/// The name of Euler angle i (0, 1, 2) of a convention: roll/pitch/yaw by axis letter
/// (Tait-Bryan) or alpha/beta/gamma (proper).
[[nodiscard]] std::string angle_name(const Convention& conv, std::size_t i);

/// The REP list for --help and for the message about an unknown REP.
[[nodiscard]] std::string rep_help();

/// Options that affect how input rows become rotations (docs/guarantees.md, "Input
/// tolerance"): a matrix with det <= 0 or a non-finite entry is always refused; one farther
/// than `tolerance` from a rotation (max |M^T M - I| or |det M - 1|) is refused, or replaced by
/// its nearest rotation with `orthonormalize`; within it, used as it is. A quaternion farther
/// than `tolerance` from unit norm likewise (normalised when accepted).
struct InputOptions {
  bool degrees = false;
  double tolerance = kInputTolerance<double>;
  bool orthonormalize = false;
};

/// A rotation as read from one row: the matrix and/or quaternion, computed on demand with the
/// library function that goes directly from the input representation.
class Rotation {
 public:
  [[nodiscard]] const Mat3d& matrix();
  [[nodiscard]] const Quatd& quaternion();

  // Set by read_rotation:
  RepKind source = RepKind::matrix;
  EulerAnglesd euler{};  ///< the input angles in radians (euler input)
  Mat3d R{};
  Quatd q{};
  bool has_matrix = false;
  bool has_quaternion = false;
};

/// What read_rotation found wrong with a row of numbers (well formed, but not a rotation).
struct InputProblem {
  std::string message;  ///< empty: the row is a rotation
  /// Set when --orthonormalize replaced the input: how far it moved (Frobenius for a matrix,
  /// | |q| - 1 | for a quaternion).
  bool replaced = false;
  double replaced_by = 0;
};

/// Turns `rep`'s numbers into a rotation under the input tolerance policy (InputOptions); an
/// axis must not be zero. Returns false with problem.message set when the row is rejected: the
/// message gives the measured deviation and the remedies (--tol with a value that accepts the
/// input, --orthonormalize; neither for det <= 0).
[[nodiscard]] bool read_rotation(const Rep& rep, const double* values, const InputOptions& options,
                                 Rotation& out, InputProblem& problem);

/// Options for the Euler angles written.
struct EulerOutputOptions {
  LockSplit split = LockSplit::third_zero;
  bool alternate = false;  ///< write the alternate solution in csv/stream output
};

/// Distance from gimbal lock (|cos middle| Tait-Bryan, |sin middle| proper) under which the
/// text output warns "near gimbal lock": there a change of one rounding error (1.1e-16) in
/// the matrix can move the outer angles by 1.1e-16 / d, i.e. more than 1e-10 rad, although
/// first +- third stays determined to rounding.
inline constexpr double kNearLockDistance = 1e-6;

/// The numbers of the `to` representation for `rotation`, in the order they are written
/// (angles in degrees when `degrees`). Returns how many (value_count(to.kind)).
/// For euler:SEQ, `solution` (when given) receives the full solution.
std::size_t output_values(const Rep& to, Rotation& rotation, bool degrees,
                          const EulerOutputOptions& euler_options, double* out,
                          EulerSolution<double>* solution = nullptr);

/// matrix -> Euler angles with the CLI's options (what output_values uses for euler:SEQ).
[[nodiscard]] EulerSolution<double> euler_solution(Rotation& rotation, const Convention& conv,
                                                   const EulerOutputOptions& options);

/// "ZYX (intrinsic: R = Rz(a1) Ry(a2) Rx(a3))".
[[nodiscard]] std::string describe_convention(const Convention& conv);

}  // namespace gimbal::cli
