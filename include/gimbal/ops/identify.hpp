#pragma once
// Which convention is this? Given rotations and the three numbers another program printed for
// each, list the Euler conventions (and angle order, unit, transpose, quaternion layout) that
// reproduce them, ranked and grouped by equivalence. docs/identify.md explains the answer.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/scalar.hpp"

namespace gimbal {

enum class AngleUnit : std::uint8_t { radians, degrees };
enum class SampleKind : std::uint8_t { matrix, quaternion };

/// One observation: a rotation and the three numbers some software printed for it.
struct IdentifySample {
  SampleKind kind = SampleKind::matrix;
  Mat3d matrix{};                      ///< row-major, as given (matrix samples)
  std::array<double, 4> quaternion{};  ///< the four numbers as printed, order unknown
  std::array<double, 3> angles{};      ///< the three printed numbers, in the printed order
  /// Half a unit in the last printed decimal of the angles, in their printed unit (0.00005 for
  /// "12.3457"); 0: exact to double rounding. printed_half_ulp() reads it off a text.
  double angle_half_ulp = 0;
  /// The same for the matrix entries or quaternion components.
  double rotation_half_ulp = 0;

  [[nodiscard]] static IdentifySample from_matrix(const Mat3d& m, const std::array<double, 3>& a) {
    IdentifySample s;
    s.kind = SampleKind::matrix;
    s.matrix = m;
    s.angles = a;
    return s;
  }
  [[nodiscard]] static IdentifySample from_quaternion(const std::array<double, 4>& q,
                                                      const std::array<double, 3>& a) {
    IdentifySample s;
    s.kind = SampleKind::quaternion;
    s.quaternion = q;
    s.angles = a;
    return s;
  }
};

/// One way to read a sample. The software's printed triple p relates to the convention's
/// angles (letter order, docs/conventions.md) by t[i] = p[position[i]] (in `unit`), and
/// those angles build the given rotation (transposed: its transpose, i.e. the angles describe
/// the passive / world-to-body / other-storage reading). For quaternion samples, the four
/// printed numbers are read in `quaternion_order`, and `jpl` reads them with the JPL product
/// (the rotation of the conjugate Hamilton quaternion).
struct IdentifyHypothesis {
  Convention convention;
  std::array<std::uint8_t, 3> position{{0, 1, 2}};
  AngleUnit unit = AngleUnit::radians;
  bool transposed = false;
  QuaternionOrder quaternion_order = QuaternionOrder::wxyz;  ///< quaternion samples only
  bool jpl = false;                                          ///< quaternion samples only

  /// Whether the software lists the angles in the convention's letter order.
  [[nodiscard]] constexpr bool letter_order() const noexcept {
    return position[0] == 0 && position[1] == 1 && position[2] == 2;
  }
};

/// Hypotheses that rebuild the same rotation from every possible sample, so no data can tell
/// them apart: intrinsic ABC with t = (a, b, c) is extrinsic CBA with (c, b, a); a JPL
/// quaternion is the transposed Hamilton one. `members[0]` is the representative (letter
/// order where a member has it, else the intrinsic one; Hamilton before JPL).
struct IdentifyGroup {
  std::vector<IdentifyHypothesis> members;
  double residual = 0;            ///< radians: worst over samples of the rebuilt-vs-given angle
  double worst_ratio = 0;         ///< worst over samples of residual / that sample's tolerance
  bool fits = false;              ///< every sample's residual within its tolerance
  std::vector<double> residuals;  ///< per sample, radians
};

/// Why a sample cannot tell many hypotheses apart (bit flags).
enum DegeneracyFlag : std::uint8_t {
  kNearIdentity = 1,    ///< rotation angle near 0: orders, sequences and R/R^T nearly coincide
  kNear180 = 2,         ///< rotation angle near 180 deg: R = R^T, so transposed readings coincide
  kNearGimbalLock = 4,  ///< middle angle at the sequence's pole: only first +- third is fixed
  kZeroAngle = 8,       ///< a printed angle near 0: sequences that differ in that axis coincide
  /// None of the above, but this sample alone fits several groups: the rotation is near one
  /// where two hypotheses coincide (e.g. a rotation symmetric under swapping two axes, where
  /// XZX (a, b, c) and YZY (c, b, a) agree), closer than the tolerance can tell.
  kCoincidence = 16,
};

/// The names of the DegeneracyFlag bits set in `flags`, in bit order, as the CLI's JSON and the
/// Python results spell them ("near_identity", "near_180_deg", "gimbal_lock", "zero_angle",
/// "coincidence").
[[nodiscard]] inline std::vector<std::string> degeneracy_names(std::uint8_t flags) {
  std::vector<std::string> n;
  if (flags & kNearIdentity) n.emplace_back("near_identity");
  if (flags & kNear180) n.emplace_back("near_180_deg");
  if (flags & kNearGimbalLock) n.emplace_back("gimbal_lock");
  if (flags & kZeroAngle) n.emplace_back("zero_angle");
  if (flags & kCoincidence) n.emplace_back("coincidence");
  return n;
}

struct IdentifySampleReport {
  std::uint8_t flags = 0;         ///< DegeneracyFlag bits
  std::size_t fitting_alone = 0;  ///< how many groups this sample alone admits (1 when generic)
  double rotation_angle = 0;      ///< of the given rotation, radians
  double tolerance = 0;           ///< radians, for the leading group's unit
  [[nodiscard]] constexpr bool degenerate() const noexcept { return flags != 0; }
};

/// What the caller already knows; each set field removes the hypotheses that contradict it.
struct IdentifyOptions {
  std::optional<AngleUnit> unit;
  std::optional<Frame> frame;
  std::optional<bool> transposed;
  std::optional<bool> letter_order;  ///< the angles come in the convention's letter order
  std::optional<QuaternionOrder> quaternion_order;
  std::optional<bool> jpl;
  std::optional<bool> proper;  ///< proper Euler (true) or Tait-Bryan (false)
  /// Radians: replaces every sample's printed-precision tolerance.
  std::optional<double> tolerance;
};

enum class IdentifyStatus : std::uint8_t {
  ok,  ///< searched (matched() says whether anything fits)
  no_samples,
  mixed_kinds,  ///< matrix and quaternion samples in one call
  bad_sample,   ///< a sample is not finite, not a rotation or not a unit quaternion: see message
  bad_option,   ///< a negative or non-finite tolerance
};

struct IdentifyResult {
  IdentifyStatus status = IdentifyStatus::ok;
  std::string message;         ///< empty when ok; otherwise what, where and the remedy
  std::size_t bad_sample = 0;  ///< 0-based index of the rejected sample (bad_sample)
  SampleKind kind = SampleKind::matrix;
  std::vector<IdentifyGroup> groups;   ///< the groups that fit, best residual first
  std::vector<IdentifyGroup> nearest;  ///< the best groups that do not fit (up to 3)
  std::vector<IdentifySampleReport> samples;
  /// What kind of further sample would separate the remaining groups (empty when one fits).
  std::vector<std::string> advice;
  [[nodiscard]] bool matched() const noexcept { return !groups.empty(); }
  /// The smallest residual over the whole space, radians (the leading group's).
  [[nodiscard]] double best_residual() const noexcept {
    return !groups.empty()    ? groups.front().residual
           : !nearest.empty() ? nearest.front().residual
                              : 0.0;
  }
};

/// Floor of the tolerance, radians: far above the double rounding of the rebuild and of any
/// source (about 1e-15 for angles of a few pi), far below the difference between two hypotheses
/// at a non-degenerate sample (of the order of the angles themselves).
inline constexpr double kIdentifyToleranceFloor = 1e-9;
/// The printed-precision tolerance is this times the first-order error bound (below): room for
/// the second-order terms and for a source that rounds once more than it prints.
inline constexpr double kIdentifyToleranceSafety = 1.25;
/// A flag is raised when a sample is this many tolerances from the degenerate configuration:
/// there the differences between hypotheses (products of the small quantity and an angle) are
/// only a few tolerances, so noise can make a wrong one fit.
inline constexpr double kIdentifyDegenerateFactor = 100;
/// Deviation of a matrix from orthogonal (max |M^T M - I|, |det M - 1|) or of a quaternion's
/// norm from 1, in half-ulps h of its printed numbers, up to which it counts as a rotation printed
/// with that precision. Entries off by at most h: each entry of E^T M + M^T E is at most
/// 2 sqrt(3) h < 3.5 h, and | |q + e| - 1 | <= |e| <= 2 h; 8 h leaves room for the quadratic
/// term and for a source that rounded once before printing.
inline constexpr double kIdentifyRotationSlack = 8;

/// Half a unit in the last decimal of a number written as text: "12.3457" -> 5e-5, "1.5e-3" ->
/// 5e-5, "-0.50" -> 5e-3. An integer ("30", "-1", "0") counts as exact (0): matrix entries 0, 1
/// and angles such as 90 are usually meant exactly; write "30.0" for a rounded one.
[[nodiscard]] inline double printed_half_ulp(std::string_view text) noexcept {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  int decimals = 0;
  bool point = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.') {
      point = true;
    } else if (c >= '0' && c <= '9') {
      if (point) ++decimals;
    } else {
      break;
    }
  }
  int exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    const char* first = text.data() + i + 1;
    if (first < text.data() + text.size() && *first == '+') ++first;
    if (std::from_chars(first, text.data() + text.size(), exponent).ec != std::errc()) exponent = 0;
  }
  const int places = decimals - exponent;  // the last digit is worth 10^-places
  if (!point && exponent >= 0) return 0.0;
  return 0.5 * std::pow(10.0, -places);
}

/// printed_half_ulp of the shortest decimal text that reads back as `value` (std::to_chars):
/// the precision a number shows when it has been printed and read back (0.1235 -> 5e-5).
[[nodiscard]] inline double shortest_half_ulp(double value) noexcept {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return r.ec == std::errc() ? printed_half_ulp(std::string_view(buf, std::size_t(r.ptr - buf)))
                             : 0.0;
}

namespace detail {

/// The six orders in which a program may list three angles: kIdentifyPositions[k][i] is the
/// printed position of the angle about the convention's i-th letter.
inline constexpr std::uint8_t kIdentifyPositions[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                                          {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
/// The 12 intrinsic sequences (each group's intrinsic member), as all_conventions() lists them.
inline constexpr Axis kIdentifySequences[12][3] = {
    {Axis::x, Axis::y, Axis::z}, {Axis::x, Axis::z, Axis::y}, {Axis::y, Axis::x, Axis::z},
    {Axis::y, Axis::z, Axis::x}, {Axis::z, Axis::x, Axis::y}, {Axis::z, Axis::y, Axis::x},
    {Axis::x, Axis::y, Axis::x}, {Axis::x, Axis::z, Axis::x}, {Axis::y, Axis::x, Axis::y},
    {Axis::y, Axis::z, Axis::y}, {Axis::z, Axis::x, Axis::z}, {Axis::z, Axis::y, Axis::z}};

/// The quaternion of a half-angle (c, s) about `axis`, as four components w x y z.
struct HalfTurn {
  double c, s;
};

/// q * (rotation by half-angle h about axis): three of the 16 products vanish per axis.
[[nodiscard]] inline std::array<double, 4> times_axis(const std::array<double, 4>& q, Axis axis,
                                                      HalfTurn h) noexcept {
  const double w = q[0], x = q[1], y = q[2], z = q[3], c = h.c, s = h.s;
  switch (axis) {
    case Axis::x:
      return {w * c - x * s, x * c + w * s, y * c + z * s, z * c - y * s};
    case Axis::y:
      return {w * c - y * s, x * c - z * s, y * c + w * s, z * c + x * s};
    default:
      return {w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s};
  }
}

/// The rotation angle between unit quaternions a and b, 2 atan2(|vec(a* b)|, |w(a* b)|):
/// full accuracy from 0 to pi (acos of a dot product or of a trace loses half the digits near
/// 0, where every fitting residual lies).
[[nodiscard]] inline double quaternion_angle(const std::array<double, 4>& a,
                                             const std::array<double, 4>& b) noexcept {
  // a* b, Hamilton product with a conjugated.
  const double w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double x = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  const double y = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  const double z = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  return 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
}

/// A prepared sample: its targets (the given rotation under each reading of its numbers, as
/// unit Hamilton quaternions w x y z) and its printed angles as half-turns in both units.
struct PreparedSample {
  std::array<std::array<double, 4>, 4> targets{};  ///< [reading]: see identify()
  std::size_t target_count = 2;
  HalfTurn half[2][3]{};  ///< [unit][printed position]
  double angle_radians[2][3]{};
  double tolerance[2]{};       ///< [unit], radians
  double rotation_angle[2]{};  ///< [quaternion order] (a matrix has one), radians
};

[[nodiscard]] inline bool all_finite(const double* v, std::size_t n) noexcept {
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

[[nodiscard]] inline std::string short_number(double v, int digits = 3) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

/// Reads one sample; false with `message` when it is not finite or not a rotation.
[[nodiscard]] inline bool prepare_sample(const IdentifySample& s, std::size_t index,
                                         const IdentifyOptions& options, PreparedSample& out,
                                         std::string& message) {
  const std::string where = "sample " + std::to_string(index + 1) + ": ";
  if (!all_finite(s.angles.data(), 3)) {
    message = where + "an angle is NaN or infinite; give three finite numbers";
    return false;
  }
  if (!(s.angle_half_ulp >= 0) || !(s.rotation_half_ulp >= 0) || !std::isfinite(s.angle_half_ulp) ||
      !std::isfinite(s.rotation_half_ulp)) {
    message = where + "the printed precision (half-ulp) must be a finite number >= 0";
    return false;
  }
  const double h = s.rotation_half_ulp;
  const double slack = std::max(kInputTolerance<double>, kIdentifyRotationSlack * h);
  if (s.kind == SampleKind::matrix) {
    if (!all_finite(s.matrix.m.data(), 9)) {
      message = where + "the matrix has a NaN or infinite entry";
      return false;
    }
    const auto check = is_rotation(s.matrix, slack);
    if (!check) {
      message = where + "the matrix is not a rotation: " + std::string(check.reason()) +
                ", max |M^T M - I| = " + short_number(check.orthogonality_error) +
                ", det = " + short_number(check.determinant) + " (allowed " + short_number(slack) +
                " for its printed precision); give a rotation matrix, or the precision it was "
                "printed with "
                "(rotation_half_ulp; Python: rotation_decimals)";
      return false;
    }
    // Within the slack but not to rounding: the nearest rotation is at most twice as far from
    // the true one as the printed matrix (triangle inequality), which the tolerance covers.
    const Mat3d R =
        is_rotation(s.matrix, kRotationTolerance<double>) ? s.matrix : nearest_rotation(s.matrix);
    const auto g = to_quaternion(R).to_wxyz();
    out.targets[0] = g;
    out.targets[1] = {g[0], -g[1], -g[2], -g[3]};  // R^T
    out.target_count = 2;
  } else {
    if (!all_finite(s.quaternion.data(), 4)) {
      message = where + "the quaternion has a NaN or infinite component";
      return false;
    }
    const auto& v = s.quaternion;
    const Quatd raw = Quatd::from_wxyz(v[0], v[1], v[2], v[3]);
    const double n = raw.norm();
    if (!(std::abs(n - 1.0) <= slack)) {
      message = where + "the quaternion is not a unit quaternion: norm " + short_number(n, 9) +
                " (| |q| - 1 | = " + short_number(std::abs(n - 1.0)) + " > " + short_number(slack) +
                " allowed for its printed precision); give a unit quaternion, or the precision it "
                "was printed "
                "with (rotation_half_ulp; Python: rotation_decimals)";
      return false;
    }
    const Quatd u = raw.normalized();
    // Readings: 0 wxyz, 1 wxyz conjugated, 2 xyzw, 3 xyzw conjugated.
    out.targets[0] = {u.w(), u.x(), u.y(), u.z()};
    out.targets[1] = {u.w(), -u.x(), -u.y(), -u.z()};
    out.targets[2] = {u.z(), u.w(), u.x(), u.y()};  // printed (x y z w) = stored (w x y z)
    out.targets[3] = {u.z(), -u.w(), -u.x(), -u.y()};
    out.target_count = 4;
  }
  for (std::size_t o = 0; o < 2; ++o) {
    const auto& t = out.targets[o * (out.target_count / 2)];
    out.rotation_angle[o] =
        2.0 * std::atan2(std::sqrt(t[1] * t[1] + t[2] * t[2] + t[3] * t[3]), std::abs(t[0]));
  }
  // First-order error bounds (docs/identify.md, "Tolerance"): an error d in one elementary
  // angle moves the rebuilt rotation by exactly |d| (the metric is bi-invariant), so three
  // angles off by at most a half-ulp each move it by at most 3 half-ulps. A matrix with entries
  // off by h is within 3h of the exact one in Frobenius norm, its nearest rotation within 6h,
  // i.e. an angle of 6h / sqrt(2) < 4.5h; a quaternion off by h per component is within 2h,
  // i.e. a rotation angle of 4h.
  const double rotation_part = (s.kind == SampleKind::matrix ? 4.5 : 4.0) * h;
  for (int u = 0; u < 2; ++u) {
    const double scale = u == 0 ? 1.0 : kPi<double> / 180.0;
    for (int k = 0; k < 3; ++k) {
      const double a = s.angles[std::size_t(k)] * scale;
      out.angle_radians[u][k] = a;
      out.half[u][k] = {std::cos(a / 2), std::sin(a / 2)};
    }
    const double printed =
        kIdentifyToleranceSafety * (3.0 * s.angle_half_ulp * scale + rotation_part);
    out.tolerance[u] =
        options.tolerance ? *options.tolerance : std::max(kIdentifyToleranceFloor, printed);
  }
  return true;
}

/// Whether hypothesis h passes the caller's constraints.
[[nodiscard]] inline bool allowed(const IdentifyHypothesis& h, SampleKind kind,
                                  const IdentifyOptions& o) noexcept {
  if (o.unit && *o.unit != h.unit) return false;
  if (o.frame && *o.frame != h.convention.frame) return false;
  if (o.transposed && *o.transposed != h.transposed) return false;
  if (o.letter_order && *o.letter_order != h.letter_order()) return false;
  if (o.proper && *o.proper != h.convention.is_proper()) return false;
  if (kind == SampleKind::quaternion) {
    if (o.quaternion_order && *o.quaternion_order != h.quaternion_order) return false;
    if (o.jpl && *o.jpl != h.jpl) return false;
  }
  return true;
}

/// The members of group (sequence, order, unit, reading), constraints applied, representative
/// first.
[[nodiscard]] inline std::vector<IdentifyHypothesis> group_members(
    std::size_t seq, std::size_t order, std::size_t unit, std::size_t reading, SampleKind kind,
    const IdentifyOptions& o) {
  const auto& ax = kIdentifySequences[seq];
  const auto& pos = kIdentifyPositions[order];
  IdentifyHypothesis in;
  in.convention = Convention::intrinsic(ax[0], ax[1], ax[2]);
  in.position = {pos[0], pos[1], pos[2]};
  in.unit = unit == 0 ? AngleUnit::radians : AngleUnit::degrees;
  IdentifyHypothesis ex = in;
  ex.convention = Convention::extrinsic(ax[2], ax[1], ax[0]);
  ex.position = {pos[2], pos[1], pos[0]};
  std::vector<IdentifyHypothesis> out;
  const bool conjugated = (reading & 1U) != 0;
  // Hamilton readings first: transposed = conjugated; then JPL: the transpose of the transpose.
  const int jpl_variants = kind == SampleKind::quaternion ? 2 : 1;
  for (int j = 0; j < jpl_variants; ++j) {
    // Letter order first, so members[0] is the one people recognise.
    const bool ex_first = ex.letter_order() && !in.letter_order();
    for (int f = 0; f < 2; ++f) {
      IdentifyHypothesis h = (f == 0) != ex_first ? in : ex;
      h.jpl = j == 1;
      h.transposed = conjugated != h.jpl;
      if (kind == SampleKind::quaternion)
        h.quaternion_order = reading >= 2 ? QuaternionOrder::xyzw : QuaternionOrder::wxyz;
      if (allowed(h, kind, o)) out.push_back(h);
    }
  }
  return out;
}

/// Degeneracy flags of a sample under hypothesis h, `near` radians from the configuration.
[[nodiscard]] inline std::uint8_t degeneracy(const PreparedSample& p, const IdentifyHypothesis& h,
                                             double near) noexcept {
  std::uint8_t flags = 0;
  const double angle = p.rotation_angle[h.quaternion_order == QuaternionOrder::xyzw ? 1 : 0];
  if (angle <= near) flags |= kNearIdentity;
  if (kPi<double> - angle <= near) flags |= kNear180;
  const int u = h.unit == AngleUnit::radians ? 0 : 1;
  for (int k = 0; k < 3; ++k)
    if (std::abs(wrap_angle(p.angle_radians[u][k])) <= near) flags |= kZeroAngle;
  const double middle = std::abs(wrap_angle(p.angle_radians[u][h.position[1]]));  // [0, pi]
  const double from_pole = h.convention.is_proper() ? std::min(middle, kPi<double> - middle)
                                                    : std::abs(middle - kHalfPi<double>);
  if (from_pole <= near) flags |= kNearGimbalLock;
  return flags;
}

/// The printed positions of the angles in the order of the intrinsic form's letters.
[[nodiscard]] inline std::array<std::uint8_t, 3> intrinsic_position(
    const IdentifyHypothesis& h) noexcept {
  const auto& p = h.position;
  return h.convention.is_intrinsic() ? p : std::array<std::uint8_t, 3>{{p[2], p[1], p[0]}};
}

[[nodiscard]] inline std::vector<std::string> separating_advice(
    const std::vector<IdentifyGroup>& groups, SampleKind kind) {
  std::vector<std::string> advice;
  if (groups.size() < 2) return advice;
  const IdentifyHypothesis& first = groups.front().members.front();
  bool unit = false, transposed = false, sequence = false, qorder = false;
  for (const auto& g : groups) {
    const IdentifyHypothesis& h = g.members.front();
    unit |= h.unit != first.unit;
    transposed |= (h.transposed != h.jpl) != (first.transposed != first.jpl);
    sequence |= h.convention.as_intrinsic() != first.convention.as_intrinsic() ||
                intrinsic_position(h) != intrinsic_position(first);
    qorder |= kind == SampleKind::quaternion && h.quaternion_order != first.quaternion_order;
  }
  if (sequence)
    advice.push_back(
        "a sample with all three angles clearly non-zero and the middle angle away from "
        "+-90 deg (Tait-Bryan) and from 0 and 180 deg (proper Euler) separates the axis "
        "sequences and angle orders");
  if (transposed)
    advice.push_back(
        "a rotation away from identity and from 180 deg (where R = R^T) separates a "
        "rotation from its transpose (active/passive, body->world/world->body)");
  if (unit) advice.push_back("angles of more than a few degrees separate degrees from radians");
  if (qorder)
    advice.push_back(
        "a rotation whose quaternion has w clearly different from x, y and z separates "
        "w-first from w-last");
  if (advice.empty())
    advice.push_back(
        "the remaining groups differ only where these samples are degenerate; add a "
        "generic sample (all angles non-zero, away from gimbal lock, 0 and 180 deg)");
  return advice;
}

}  // namespace detail

/// Searches every hypothesis (24 conventions x 6 angle orders x radians/degrees x R/R^T, and
/// for quaternion samples x w-first/w-last x Hamilton/JPL) and returns the groups that fit all
/// samples, ranked by residual: the rotation angle, worst over samples, between the rotation a
/// hypothesis rebuilds from the printed angles and the given one. A sample's tolerance follows
/// its printed precision (angle_half_ulp, rotation_half_ulp; docs/identify.md, "Tolerance"),
/// never below kIdentifyToleranceFloor, or is options.tolerance. Never throws for bad data:
/// status and message say what is wrong and where. All samples must be of one kind.
[[nodiscard]] inline IdentifyResult identify(const std::vector<IdentifySample>& samples,
                                             const IdentifyOptions& options = {}) {
  IdentifyResult result;
  if (samples.empty()) {
    result.status = IdentifyStatus::no_samples;
    result.message = "no samples: give at least one rotation with its three printed angles";
    return result;
  }
  if (options.tolerance && !(*options.tolerance >= 0 && std::isfinite(*options.tolerance))) {
    result.status = IdentifyStatus::bad_option;
    result.message = "tolerance must be a finite number >= 0 (radians)";
    return result;
  }
  result.kind = samples.front().kind;
  std::vector<detail::PreparedSample> prepared(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].kind != result.kind) {
      result.status = IdentifyStatus::mixed_kinds;
      result.bad_sample = i;
      result.message = "sample " + std::to_string(i + 1) + " is a " +
                       (samples[i].kind == SampleKind::matrix ? "matrix" : "quaternion") +
                       " but sample 1 is a " +
                       (result.kind == SampleKind::matrix ? "matrix" : "quaternion") +
                       "; give all samples in one representation (convert them first)";
      return result;
    }
    if (!detail::prepare_sample(samples[i], i, options, prepared[i], result.message)) {
      result.status = IdentifyStatus::bad_sample;
      result.bad_sample = i;
      return result;
    }
  }

  // Every group: 12 intrinsic sequences x 6 orders x 2 units x readings (2 for a matrix: R or
  // R^T; 4 for a quaternion: wxyz or xyzw, each plain or conjugated).
  const std::size_t readings = prepared.front().target_count;
  const std::size_t n = samples.size();
  constexpr std::size_t kBuilds = std::size_t{12} * 6 * 2;
  std::vector<double> worst(kBuilds * readings, 0.0), ratio(kBuilds * readings, 0.0);
  std::vector<double> residual(kBuilds * readings * n);
  std::vector<std::size_t> fit_alone_count(n, 0);
  std::vector<std::uint8_t> alone(kBuilds * readings * n);
  for (std::size_t i = 0; i < n; ++i) {
    const detail::PreparedSample& p = prepared[i];
    for (std::size_t seq = 0; seq < 12; ++seq) {
      const auto& ax = detail::kIdentifySequences[seq];
      for (std::size_t order = 0; order < 6; ++order) {
        const auto& pos = detail::kIdentifyPositions[order];
        for (std::size_t u = 0; u < 2; ++u) {
          // Intrinsic: q = q_a1(t1) q_a2(t2) q_a3(t3), t_i the printed number at pos[i].
          std::array<double, 4> q{p.half[u][pos[0]].c, 0, 0, 0};
          q[1 + std::size_t(ax[0])] = p.half[u][pos[0]].s;
          q = detail::times_axis(q, ax[1], p.half[u][pos[1]]);
          q = detail::times_axis(q, ax[2], p.half[u][pos[2]]);
          const std::size_t build = (seq * 6 + order) * 2 + u;
          for (std::size_t r = 0; r < readings; ++r) {
            const std::size_t g = build * readings + r;
            const double e = detail::quaternion_angle(q, p.targets[r]);
            residual[g * n + i] = e;
            worst[g] = std::max(worst[g], e);
            const double t = p.tolerance[u];
            const double rt = t > 0 ? e / t : (e > 0 ? HUGE_VAL : 0.0);
            ratio[g] = std::max(ratio[g], rt);
            alone[g * n + i] = rt <= 1.0;
          }
        }
      }
    }
  }

  // Groups in rank order; members (with the caller's constraints) built only for those kept.
  std::vector<std::size_t> order_by_residual(worst.size());
  for (std::size_t g = 0; g < worst.size(); ++g) order_by_residual[g] = g;
  std::stable_sort(order_by_residual.begin(), order_by_residual.end(),
                   [&](std::size_t a, std::size_t b) { return worst[a] < worst[b]; });
  for (std::size_t g : order_by_residual) {
    const std::size_t r = g % readings, build = g / readings;
    const std::size_t u = build % 2, order = (build / 2) % 6, seq = build / 12;
    auto members = detail::group_members(seq, order, u, r, result.kind, options);
    if (members.empty()) continue;  // excluded by what the caller fixed
    for (std::size_t i = 0; i < n; ++i) fit_alone_count[i] += alone[g * n + i];
    const bool fits = ratio[g] <= 1.0;
    if (!fits && result.nearest.size() >= 3) continue;
    IdentifyGroup group;
    group.members = std::move(members);
    group.residual = worst[g];
    group.worst_ratio = ratio[g];
    group.fits = fits;
    group.residuals.assign(residual.begin() + std::ptrdiff_t(g * n),
                           residual.begin() + std::ptrdiff_t(g * n + n));
    (fits ? result.groups : result.nearest).push_back(std::move(group));
  }

  const IdentifyGroup* lead = result.matched()          ? &result.groups.front()
                              : !result.nearest.empty() ? &result.nearest.front()
                                                        : nullptr;
  result.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    IdentifySampleReport& rep = result.samples[i];
    rep.fitting_alone = fit_alone_count[i];
    if (lead) {
      const IdentifyHypothesis& h = lead->members.front();
      rep.rotation_angle =
          prepared[i].rotation_angle[h.quaternion_order == QuaternionOrder::xyzw ? 1 : 0];
      const std::size_t u = h.unit == AngleUnit::radians ? 0 : 1;
      rep.tolerance = prepared[i].tolerance[u];
      rep.flags = detail::degeneracy(prepared[i], h, kIdentifyDegenerateFactor * rep.tolerance);
      if (rep.flags == 0 && rep.fitting_alone > 1) rep.flags = kCoincidence;
    }
  }
  result.advice = detail::separating_advice(result.groups, result.kind);
  return result;
}

}  // namespace gimbal
