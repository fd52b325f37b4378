#pragma once
// "Copy as": the rotation on the page as code for gimbal C++, gimbal Python, the gimbal CLI,
// SciPy, Eigen, transforms3d and ROS tf2, using the peer mapping of docs/conventions.md
// ("Equivalent calls in other libraries"). Numbers are written in the shortest form that
// reads back as the same double, so each snippet gives the page's rotation exactly.

#include <string>

#include "gimbal/gimbal.hpp"
#include "json.hpp"
#include "rep.hpp"

namespace gimbal::web {

/// Writes a JSON object {cpp, python, cli, scipy, eigen, transforms3d, tf2}. `values` are the
/// input numbers as read (angles in degrees when `degrees`); q and R the input's rotation;
/// `input` the page's tolerance and "Use the nearest rotation", which the CLI snippet (`--tol`,
/// `--orthonormalize`) and the gimbal Python quaternion snippet (`tol=`, `orthonormalize=True`)
/// carry when they are not the defaults, so those accept what the page accepted.
/// `euler` is the page's Euler output convention (its name); where the CLI would print another
/// (rpy for a non-Euler input without `to`), the CLI snippet adds the command that prints it.
/// The SciPy snippet leaves a `Rotation` in `rotation`, the transforms3d one a 3x3 array in
/// `world_from_body` (the pytest suite runs both).
void write_snippets(Json& j, const cli::Rep& from, const double* values, bool degrees,
                    const Quatd& q, const Mat3d& R, const std::string& to, const std::string& euler,
                    const cli::InputOptions& input);

}  // namespace gimbal::web
