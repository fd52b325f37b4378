#pragma once
// --from-frame / --to-frame on `gimbal convert`, and `gimbal frames` (docs/frames.md, "CLI").
// The option parsing and the conversion live here so that convert.cpp and main.cpp carry only
// a few lines of hooks.

#include <optional>
#include <string>

#include "gimbal/convert/frame_change.hpp"

namespace CLI {
class App;
}

namespace gimbal::cli {

class Rotation;

/// The two frame options as given (empty: not given).
struct FrameOptions {
  std::string from, to;
};

/// --from-frame and --to-frame take a value (for main.cpp's argument normalisation, which moves
/// every other word after the command behind "--" as VALUES).
[[nodiscard]] inline bool is_frame_option(const std::string& arg) {
  return arg == "--from-frame" || arg == "--to-frame";
}

/// Adds --from-frame and --to-frame to `convert`, storing into `options`.
void add_frame_options(CLI::App& convert, FrameOptions& options);

/// The resolved change, or none when neither option is given.
class FrameHook {
 public:
  /// Parses and checks both options; on a usage error prints it ("gimbal: ...", with the valid
  /// forms or the handedness reason) and returns false (exit status 2).
  [[nodiscard]] bool init(const FrameOptions& options);
  /// Rewrites `rotation` (world_from_body in the --from-frame pair) for the --to-frame pair:
  /// R' = C_w R C_b^T; a quaternion input keeps its quaternion path (the sign rule).
  void apply(Rotation& rotation) const;
  /// Rewrites a pose the same way: R' = C_w R C_b^T, t' = C_w t.
  void apply(Posed& pose) const;
  [[nodiscard]] bool active() const noexcept { return change_.has_value(); }

 private:
  std::optional<FrameChange<double>> change_;
};

/// `gimbal frames`: the frame presets and the ecosystem presets, with their sources.
int run_frames();

}  // namespace gimbal::cli
