#pragma once
// Identify learns frames: besides the Euler conventions of identify(), try the rotation rewritten
// for another frame pair (R' = C_w R C_b^T, convert/frame_change.hpp) before it was printed:
// "your numbers are ROS rpy of this rotation after ENU -> NED, FLU -> FRD". docs/identify.md,
// "Frames", and docs/frames.md.

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "gimbal/convert/frame_change.hpp"
#include "gimbal/core/frame.hpp"
#include "gimbal/ops/identify.hpp"

namespace gimbal {

/// One change of frames tried: the samples' rotations are taken as world_from_body in `from`
/// and rewritten for `to` before the printed numbers are matched.
struct IdentifyFrameChange {
  std::string from, to;             ///< "ENU:FLU", "NED:FRD"
  Mat3d world = Mat3d::identity();  ///< C_w
  Mat3d body = Mat3d::identity();   ///< C_b
};

/// A change under which some hypothesis fits, with identify()'s answer for the rewritten samples.
struct IdentifyFrameMatch {
  IdentifyFrameChange change;
  IdentifyResult result;
};

struct IdentifyFramesResult {
  IdentifyResult plain;  ///< identify() on the samples as given (no change of frames)
  /// The changes under which something fits, best leading residual first; residuals at
  /// kIdentifyToleranceFloor or below tie and keep the order of identify_frame_changes() (the
  /// preset pairs in frame_identify_pairs() order, then the signed permutations).
  std::vector<IdentifyFrameMatch> matches;
  std::size_t changes_tried = 0;
  [[nodiscard]] bool matched() const noexcept { return plain.matched() || !matches.empty(); }
};

/// The frame pairs whose mutual changes identify_frames tries: the ecosystems and the common
/// body/world mixes (world:body).
[[nodiscard]] inline std::vector<const char*> frame_identify_pairs() {
  return {"enu:flu", "ned:frd", "enu:frd", "ned:flu", "unity",
          "unreal",  "blender", "gltf",    "rdf",     "rub"};
}

/// The changes identify_frames tries, without the identity and without duplicates (two pairs
/// of pairs with the same C_w and C_b): every ordered pair of frame_identify_pairs(); with
/// `all_signed_permutations`, also every (C_w, C_b) of signed permutations with
/// det C_w = det C_b (48 x 24 = 1152 in all), named FLU:FLU -> the letters they lead to.
[[nodiscard]] inline std::vector<IdentifyFrameChange> identify_frame_changes(
    bool all_signed_permutations) {
  std::vector<IdentifyFrameChange> out;
  const auto add = [&](const FramePair& a, const FramePair& b) {
    IdentifyFrameChange c;
    c.world = basis_change<double>(a.world, b.world);
    c.body = basis_change<double>(a.body, b.body);
    if (c.world == Mat3d::identity() && c.body == Mat3d::identity()) return;
    if (determinant(c.world) != determinant(c.body)) return;
    for (const IdentifyFrameChange& e : out)
      if (e.world == c.world && e.body == c.body) return;
    c.from = a.name();
    c.to = b.name();
    out.push_back(std::move(c));
  };
  const auto names = frame_identify_pairs();
  for (const char* a : names)
    for (const char* b : names) add(*FramePair::parse(a), *FramePair::parse(b));
  if (all_signed_permutations) {
    static const char* const kLines[3][2] = {{"F", "B"}, {"L", "R"}, {"U", "D"}};
    static constexpr int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                         {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::vector<FrameConvention> all;
    for (const auto& p : kPerms)
      for (int s = 0; s < 8; ++s) {
        std::string l;
        for (int i = 0; i < 3; ++i) l += kLines[p[i]][(s >> i) & 1];
        all.push_back(*FrameConvention::parse(l));
      }
    const FramePair flu{*FrameConvention::parse("flu"), *FrameConvention::parse("flu")};
    for (const FrameConvention& w : all)
      for (const FrameConvention& b : all) add(flu, FramePair{w, b});
  }
  return out;
}

namespace detail {

/// The samples rewritten by `c`: a matrix as C_w M C_b^T; a quaternion read in `order`, changed
/// by the sign rule and written back in `order`.
[[nodiscard]] inline std::vector<IdentifySample> changed_samples(
    const std::vector<IdentifySample>& samples, const IdentifyFrameChange& c,
    QuaternionOrder order) {
  FrameChange<double> fc;
  fc.world = c.world;
  fc.body = c.body;
  std::vector<IdentifySample> out = samples;
  for (IdentifySample& s : out) {
    if (s.kind == SampleKind::matrix) {
      s.matrix = change_frame(fc, s.matrix);
    } else {
      const Quatd q = Quatd::from(order, s.quaternion.data());
      change_frame(fc, q).store(order, s.quaternion.data());
    }
  }
  return out;
}

}  // namespace detail

/// identify() on the samples as given, then on the samples rewritten by each change of
/// identify_frame_changes(all_signed_permutations). Quaternion samples are tried in both
/// component orders (unless options fix one), Hamilton only (a JPL reading of a changed
/// quaternion is not a change of frames). A bad sample is reported by `plain` and nothing else
/// is tried.
[[nodiscard]] inline IdentifyFramesResult identify_frames(
    const std::vector<IdentifySample>& samples, const IdentifyOptions& options = {},
    bool all_signed_permutations = false) {
  IdentifyFramesResult r;
  r.plain = identify(samples, options);
  if (r.plain.status != IdentifyStatus::ok) return r;
  const bool quaternion = samples.front().kind == SampleKind::quaternion;
  std::vector<QuaternionOrder> orders = {QuaternionOrder::wxyz};
  if (quaternion)
    orders = options.quaternion_order
                 ? std::vector<QuaternionOrder>{*options.quaternion_order}
                 : std::vector<QuaternionOrder>{QuaternionOrder::wxyz, QuaternionOrder::xyzw};
  for (const IdentifyFrameChange& c : identify_frame_changes(all_signed_permutations)) {
    ++r.changes_tried;
    for (const QuaternionOrder o : orders) {
      IdentifyOptions opt = options;
      if (quaternion) {
        opt.quaternion_order = o;
        opt.jpl = false;
      }
      IdentifyResult res = identify(detail::changed_samples(samples, c, o), opt);
      if (res.status == IdentifyStatus::ok && res.matched())
        r.matches.push_back({c, std::move(res)});
    }
  }
  // Residuals at the floor (exact to rounding) tie, so that among exact explanations the preset
  // pairs come first, in their order, instead of the rounding noise deciding.
  const auto key = [](const IdentifyFrameMatch& m) {
    const double e = m.result.best_residual();
    return e <= kIdentifyToleranceFloor ? 0.0 : e;
  };
  std::stable_sort(
      r.matches.begin(), r.matches.end(),
      [&](const IdentifyFrameMatch& a, const IdentifyFrameMatch& b) { return key(a) < key(b); });
  return r;
}

}  // namespace gimbal
