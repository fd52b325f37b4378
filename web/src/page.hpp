#pragma once
// The page's whole model: one request (the state of the page, in the words of the URL
// fragment) in, one JSON answer out. Every number the page shows is computed here, by
// gimbal's core and the CLI's own REP code (apps/cli/rep.cpp); the JavaScript only lays it out.

#include <string>
#include <string_view>

namespace gimbal::web {

/// `request` is `key=value` fields separated by '\x1f' (the unit separator, never typed):
///   op      convert (default) | step | drag | identify | defaults (the controls' defaults:
///           {"ok":true,"tolerance":1e-05})
///   from    a REP (docs/cli.md): matrix, euler:SEQ, quat, quat:xyzw, axisangle, rotvec
///   deg     1: angles in degrees, else radians
///   values  the input text (any paste format, see paste.hpp)
///   to      optional REP to emphasise; euler:SEQ also picks the Euler output's convention
///   split   third (default) | first: which angle is set to 0 at gimbal lock
///   digits  1..17 significant digits of each group's largest value (default 10; display.hpp)
///   full    1: every number at full precision (shortest round-trip; also the older digits=0)
///   euler   SEQ: the Euler output's convention when neither `to` nor `from` is Euler angles
///           (the page's last one shown; default ZYX, the tutorial's)
///   tol     the input tolerance on max |M^T M - I|, |det M - 1| or | |q| - 1 | (default
///           kInputTolerance<double> = 1e-5, the CLI's --tol; docs/guarantees.md, "Input
///           tolerance")
///   ortho   1: replace a matrix beyond the tolerance by the nearest rotation, normalise a
///           quaternion (the CLI's --orthonormalize); a matrix with det <= 0 is refused all the
///           same
///   s       (op=step) animation parameter in [0, 3]
///   dx, dy, cam (op=drag) drag in pixels and the camera's world_from_camera quaternion x,y,z,w
///   ida     (op=identify) the three angles another program printed for the input rotation
/// Returns the JSON answer (docs/web.md, "The WebAssembly module").
[[nodiscard]] std::string handle_request(std::string_view request);

}  // namespace gimbal::web
