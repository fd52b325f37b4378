// Out-of-line parts of rotation_input.hpp.

#include "rotation_input.hpp"

namespace gimbal::python {

RotationPolicy take_policy(const py::object& tol, bool orthonormalize, bool check) {
  RotationPolicy p;
  p.orthonormalize = orthonormalize;
  p.check = check;
  if (!tol.is_none()) {
    const double t = tol.cast<double>();
    if (!(t >= 0) || !std::isfinite(t)) throw py::value_error("tol: must be a finite number >= 0");
    p.tol = t;
  }
  if (orthonormalize && !check)
    throw py::value_error("orthonormalize: needs check=True (check=False skips the test that "
                          "finds what to orthonormalise)");
  return p;
}

}  // namespace gimbal::python
