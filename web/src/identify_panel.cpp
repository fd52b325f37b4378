#include "identify_panel.hpp"

#include <algorithm>

#include "gimbal/ops/identify.hpp"
#include "gimbal/ops/identify_calls.hpp"

namespace gimbal::web {

namespace {

using cli::RepKind;

double half_ulp(const std::vector<std::string>& tokens) {
  double h = 0;
  for (const std::string& t : tokens) h = std::max(h, printed_half_ulp(t));
  return h;
}

void groups(Json& j, const char* name, const std::vector<IdentifyGroup>& list, SampleKind kind,
            const Display& display) {
  j.key(name).open('[');
  for (const IdentifyGroup& g : list) {
    j.open('{');
    j.key("text").v(describe(g.members.front(), kind));
    j.key("members").open('[');
    for (std::size_t k = 1; k < g.members.size(); ++k) j.v(describe(g.members[k], kind));
    j.close(']');
    j.key("residual").v(g.residual);
    j.key("residual_text").v(measure(g.residual, display));
    j.key("fits").v(g.fits);
    j.key("software").open('[');
    for (const std::string& s : named_software(g, kind)) j.v(s);
    j.close(']');
    j.key("calls").open('[');
    for (const IdentifyCall& c : reproducing_calls(g, kind))
      j.open('{').key("library").v(c.library).key("code").v(c.code).close('}');
    j.close(']');
    j.close('}');
  }
  j.close(']');
}

}  // namespace

void write_identify(Json& j, const cli::Rep& from, const double* v, const PasteResult& typed,
                    cli::Rotation& rotation, const std::string& angles_text,
                    const Display& display) {
  j.key("identify").open('{');
  double a[3];
  const PasteResult angles =
      parse_pasted(angles_text, 3, "the three angles as the other software printed them", a);
  if (!angles.ok) {
    j.key("ok").v(false).key("message").v(angles.message).close('}');
    return;
  }
  IdentifySample s;
  if (from.kind == RepKind::quat_wxyz || from.kind == RepKind::quat_xyzw) {
    // The four numbers as printed.
    s = IdentifySample::from_quaternion({v[0], v[1], v[2], v[3]}, {a[0], a[1], a[2]});
    s.rotation_half_ulp = half_ulp(typed.tokens);
  } else if (from.kind == RepKind::matrix) {
    s = IdentifySample::from_matrix(
        Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]), {a[0], a[1], a[2]});
    s.rotation_half_ulp = half_ulp(typed.tokens);
  } else {
    s = IdentifySample::from_matrix(rotation.matrix(), {a[0], a[1], a[2]});
  }
  s.angle_half_ulp = half_ulp(angles.tokens);
  // The page's quat and quat:xyzw name the component order; plain `quat` is w x y z.
  IdentifyOptions options;
  if (from.kind == RepKind::quat_wxyz) options.quaternion_order = QuaternionOrder::wxyz;
  if (from.kind == RepKind::quat_xyzw) options.quaternion_order = QuaternionOrder::xyzw;
  const IdentifyResult r = identify({s}, options);
  if (r.status != IdentifyStatus::ok) {
    j.key("ok").v(false).key("message").v(r.message).close('}');
    return;
  }
  j.key("ok").v(true);
  groups(j, "groups", r.groups, r.kind, display);
  groups(j, "nearest", r.nearest, r.kind, display);
  j.key("advice").open('[');
  for (const std::string& line : r.advice) j.v(line);
  j.close(']');
  j.close('}');
}

}  // namespace gimbal::web
