// gimbal frames: the frame presets (letters, handedness, sources) and the ecosystem presets.

#include <cstdio>
#include <string>

#include "frame_options.hpp"

namespace gimbal::cli {

int run_frames() {
  std::string s =
      "Frames: the directions of +x +y +z (F/B L/R U/D for bodies and cameras, N/S E/W U/D for\n"
      "world frames; forward = north when a body frame meets a world frame). Any three such\n"
      "letters are a frame too, e.g. FLU, NED, RDF.\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-8s %-4s %-6s %s\n", "name", "xyz", "hand", "meaning");
  s += line;
  for (const FramePreset& p : frame_presets()) {
    const FrameConvention f = *FrameConvention::parse(p.name);
    std::snprintf(line, sizeof line, "  %-8s %-4s %-6s %s (%s)\n", p.name, p.letters,
                  f.is_right_handed() ? "right" : "left", p.meaning, p.source);
    s += line;
  }
  s += "\nEcosystems (--from-frame / --to-frame NAME gives WORLD:BODY):\n";
  for (const Ecosystem& e : ecosystem_presets()) {
    const FramePair pr = ecosystem_frames(e);
    std::snprintf(line, sizeof line, "  %-8s %-8s euler:%s, %s; quaternion %s (%s)\n", e.name,
                  pr.name().c_str(), e.convention.name().c_str(), e.numbers,
                  e.quaternion_order == QuaternionOrder::wxyz ? "w x y z" : "x y z w", e.source);
    s += line;
  }
  s += "\nUse: gimbal convert --from quat:xyzw --to quat --from-frame ros --to-frame px4 0 0 0 1\n"
       "A pair must not mix a left-handed and a right-handed frame (enu:unity): its rotation\n"
       "would be a reflection. docs/frames.md has the model and the sign rule.\n";
  std::fwrite(s.data(), 1, s.size(), stdout);
  return 0;
}

}  // namespace gimbal::cli
