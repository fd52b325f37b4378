// gimbal resample: a timed log of rotations evaluated at new times, by the rotation spline
// (continuous angular velocity and acceleration) or piecewise slerp (docs/series.md).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "gimbal/ops/rotation_spline.hpp"
#include "series_log.hpp"

namespace gimbal::cli {

namespace {

/// The times of --at FILE: one number per line (the first number of a csv row), blank lines,
/// '#' comments and a first line that is not a number (a header) skipped.
int read_times_file(const std::string& path, std::vector<double>& out) {
  std::ifstream f(path);
  if (!f) {
    std::fprintf(stderr, "gimbal: --at %s: cannot open the file\n", path.c_str());
    return kExitBadInput;
  }
  std::string line;
  std::size_t row = 0;
  bool first = true;
  while (std::getline(f, line)) {
    ++row;
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    const std::string field = line.substr(start, line.find_first_of(", \t\r", start) - start);
    char* end = nullptr;
    const double t = std::strtod(field.c_str(), &end);
    if (end == field.c_str() || *end != '\0') {
      if (first) {
        first = false;
        continue;  // a header
      }
      std::fprintf(stderr, "gimbal: --at %s, row %zu: \"%s\" is not a number\n", path.c_str(), row,
                   field.c_str());
      return kExitBadInput;
    }
    first = false;
    out.push_back(t);
  }
  return kExitOk;
}

}  // namespace

int run_resample(const ResampleArgs& args) {
  const char sep = args.log.format == Format::csv ? ',' : ' ';
  SeriesLog log;
  if (const int st = read_series_log(args.log, sep, log); st != kExitOk) return st;
  Rep to = log.from;
  if (!args.to.empty()) {
    const auto r = parse_rep(args.to);
    if (!r) {
      std::fprintf(stderr, "gimbal: unknown representation '%s'\n%s", args.to.c_str(),
                   rep_help().c_str());
      return kExitBadInput;
    }
    to = *r;
  }
  std::vector<double> at;
  if (!args.at.empty()) {
    if (const int st = read_times_file(args.at, at); st != kExitOk) return st;
  } else {
    // t0, t0 + 1/rate, ... up to the last sample (inclusive within rounding of the step count).
    const double t0 = log.times.front(), span = log.times.back() - t0;
    const auto steps = static_cast<std::size_t>(std::floor(span * args.rate * (1 + 1e-12)));
    at.reserve(steps + 1);
    for (std::size_t k = 0; k <= steps; ++k)
      at.push_back(std::fmin(t0 + static_cast<double>(k) / args.rate, log.times.back()));
  }
  for (std::size_t i = 0; i < at.size(); ++i)
    if (!(at[i] >= log.times.front() && at[i] <= log.times.back())) {
      std::fprintf(stderr,
                   "gimbal: --at %s, time %zu (%s) lies outside the log's time range [%s, %s]; "
                   "resample does "
                   "not extrapolate\n",
                   args.at.c_str(), i + 1, format_double(at[i]).c_str(),
                   format_double(log.times.front()).c_str(),
                   format_double(log.times.back()).c_str());
      return kExitBadInput;
    }
  std::vector<Quatd> q(at.size());
  SeriesStatus st;
  if (args.method == "slerp") {
    st = slerp_series(log.times.data(), log.rotations.data(), log.times.size(), at.data(),
                      at.size(), q.data());
  } else {
    RotationSpline<double> spline;
    st = spline.fit(log.times.data(), log.rotations.data(), log.times.size());
    if (st) st = spline.evaluate(at.data(), at.size(), q.data());
  }
  if (!st) {
    std::fprintf(stderr, "gimbal: %s (index %zu)\n", st.reason(), st.index);
    return kExitBadInput;
  }
  auto out = std::make_unique<Output>(1);
  if (log.has_header) {
    std::string h = log.time_name;
    for (const auto& name : output_names(to, args.log.degrees)) h += sep + name;
    out->write(h + "\n");
  }
  EulerOutputOptions eo;
  double v[10];
  Quatd previous;
  for (std::size_t i = 0; i < at.size(); ++i) {
    Rotation rotation;
    rotation.source = RepKind::quat_wxyz;
    // A series keeps the previous row's quaternion sign (q and -q are the same rotation).
    Quatd qi = q[i];
    const auto p = previous.to_wxyz(), c = qi.to_wxyz();
    if (i > 0 && p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3] * c[3] < 0)
      qi = Quatd::from_wxyz(-c[0], -c[1], -c[2], -c[3]);
    previous = qi;
    rotation.q = qi;
    rotation.has_quaternion = true;
    v[0] = at[i];
    const std::size_t n = output_values(to, rotation, args.log.degrees, eo, v + 1);
    if (to.kind == RepKind::quat_wxyz || to.kind == RepKind::quat_xyzw) {
      const auto c2 = to.kind == RepKind::quat_wxyz ? qi.to_wxyz() : qi.to_xyzw();
      for (std::size_t k = 0; k < 4; ++k) v[1 + k] = c2[k];
    }
    write_series_row(*out, "", v, n + 1, sep, args.log.digits);
  }
  return kExitOk;
}

}  // namespace gimbal::cli
