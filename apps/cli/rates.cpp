// gimbal rates: the angular velocity of a timed log of rotations, per row (central
// differences on SO(3), one-sided at the two ends; docs/series.md).

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "gimbal/ops/angular_velocity.hpp"
#include "series_log.hpp"

namespace gimbal::cli {

int run_rates(const RatesArgs& args) {
  const char sep = args.log.format == Format::csv ? ',' : ' ';
  SeriesLog log;
  if (const int st = read_series_log(args.log, sep, log); st != kExitOk) return st;
  const VelocityFrame frame = args.frame == "world" ? VelocityFrame::fixed : VelocityFrame::body;
  std::vector<Vec3d> omega(log.times.size());
  const SeriesStatus st = angular_velocity(log.times.data(), log.rotations.data(), log.times.size(),
                                           frame, omega.data());
  if (!st) {
    std::fprintf(stderr, "gimbal: %s (row index %zu)\n", st.reason(), st.index);
    return kExitBadInput;
  }
  auto out = std::make_unique<Output>(1);
  if (log.has_header) {
    std::string h;
    for (const auto& name : log.kept_names) h += name + sep;
    const std::string unit = args.log.degrees ? "deg_s" : "rad_s";
    h += "wx_" + unit + sep + "wy_" + unit + sep + "wz_" + unit + "\n";
    out->write(h);
  }
  const double scale = args.log.degrees ? 180.0 / kPi<double> : 1.0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double v[3] = {scale * omega[i][0], scale * omega[i][1], scale * omega[i][2]};
    write_series_row(*out, log.kept[i], v, 3, sep, args.log.digits);
  }
  return kExitOk;
}

}  // namespace gimbal::cli
