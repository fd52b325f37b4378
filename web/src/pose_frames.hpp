#pragma once
// The page's poses and frames (docs/web.md, "Poses and frames"): the optional translation p,
// the pose outputs (4x4 matrix, translation + quaternion, unit dual quaternion, twist), and the
// change of frames between the input's world:body pair and the output's, exactly as
// `gimbal convert --from-frame A --to-frame B` makes it (apps/cli/frame_options.cpp).

#include <optional>
#include <string>

#include "display.hpp"
#include "gimbal/convert/frame_change.hpp"
#include "gimbal/core/pose.hpp"
#include "json.hpp"
#include "rep.hpp"  // apps/cli: Rotation, EulerOutputOptions

namespace gimbal::web {

/// The request's `ff` and `tf` (world:body pairs, ecosystems or one frame for both).
struct PageFrames {
  std::optional<FramePair> from, to;
  std::optional<FrameChange<double>> change;  ///< set when both are given and compatible
  std::optional<FrameChange<double>> back;    ///< the reverse change (for the drag)
};

/// Reads the two fields; returns "" or the error message, with `field` set to "ff" or "tf".
/// Both empty: no change. One alone is an error, as in the CLI.
[[nodiscard]] std::string read_frames(const std::string& ff, const std::string& tf, PageFrames& out,
                                      std::string& field);

/// Rewrites `rotation` (world_from_body in the pair `c` comes from) for the other pair:
/// R' = C_w R C_b^T; a quaternion input keeps its quaternion path (the sign rule), as the CLI.
void change_rotation(const FrameChange<double>& c, cli::Rotation& rotation);

/// The members "pose_outputs" (the four pose representations, as displayed and at full
/// precision) for `pose`.
void pose_outputs_member(Json& j, const Display& d, const Posed& pose, bool degrees,
                         const cli::EulerOutputOptions& euler);

/// Scene members for the 3D view: "p" (the translation), "p_shown" (p scaled to at most
/// kShownLength, where the body frame is drawn), "world_labels" and "body_labels" (the output
/// pair's axis letters; empty without frames), "frames" text.
void pose_scene_members(Json& j, const Posed& pose, const PageFrames& frames);

/// The sentence the 3D view's description adds for p and the frames ("" when p = 0 and no
/// frames).
[[nodiscard]] std::string pose_words(const Posed& pose, const PageFrames& frames);

/// The longest p the view draws at its length; a longer one is drawn scaled to it.
inline constexpr double kShownLength = 1.2;

}  // namespace gimbal::web
