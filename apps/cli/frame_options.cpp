// --from-frame / --to-frame (world:body pairs, ecosystems, one frame for both sides) and the
// conversion of a rotation between them (convert/frame_change.hpp).

#include "frame_options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "rep.hpp"

namespace gimbal::cli {

void add_frame_options(CLI::App& convert, FrameOptions& options) {
  convert
      .add_option("--from-frame", options.from,
                  "The input's frames WORLD:BODY (enu:flu, ned:frd, unity:unity, ...), an\n"
                  "ecosystem (ros, px4, unity, unreal, blender) or one frame for both; the\n"
                  "rotation maps BODY coordinates to WORLD coordinates. Needs --to-frame")
      ->type_name("FRAMES");
  convert
      .add_option("--to-frame", options.to,
                  "The output's frames, as --from-frame: R' = C_w R C_b^T (`gimbal frames`)")
      ->type_name("FRAMES");
}

bool FrameHook::init(const FrameOptions& options) {
  change_.reset();
  if (options.from.empty() && options.to.empty()) return true;
  if (options.from.empty() || options.to.empty()) {
    std::fprintf(stderr,
                 "gimbal: %s needs %s too (the frames the rotation is rewritten from and to; "
                 "e.g. --from-frame enu:flu --to-frame ned:frd)\n",
                 options.from.empty() ? "--to-frame" : "--from-frame",
                 options.from.empty() ? "--from-frame" : "--to-frame");
    return false;
  }
  const auto from = FramePair::parse(options.from);
  const auto to = FramePair::parse(options.to);
  if (!from || !to) {
    const bool bad_from = !from;
    std::fprintf(stderr, "gimbal: %s: %s\n", bad_from ? "--from-frame" : "--to-frame",
                 frame_pair_parse_error(bad_from ? options.from : options.to).c_str());
    return false;
  }
  const FrameChange<double> c = frame_change<double>(*from, *to);
  if (!c) {
    std::fprintf(stderr, "gimbal: --from-frame %s --to-frame %s: %s\n", from->name().c_str(),
                 to->name().c_str(), c.reason());
    return false;
  }
  change_ = c;
  return true;
}

void FrameHook::apply(Posed& pose) const {
  if (change_) pose = change_frame(*change_, pose);
}

void FrameHook::apply(Rotation& rotation) const {
  if (!change_) return;
  const bool quat_input =
      rotation.source == RepKind::quat_wxyz || rotation.source == RepKind::quat_xyzw;
  if (quat_input) {
    rotation.q = change_frame(*change_, rotation.quaternion());
    rotation.has_quaternion = true;
    rotation.has_matrix = false;
    return;
  }
  rotation.R = change_frame(*change_, rotation.matrix());
  rotation.has_matrix = true;
  rotation.has_quaternion = false;
  rotation.source = RepKind::matrix;
}

}  // namespace gimbal::cli
