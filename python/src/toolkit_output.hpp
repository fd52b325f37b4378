#pragma once
// What the toolkit bindings share (bind_rotvec.cpp, bind_toolkit.cpp): a call's output array and
// the batch engine's input checks under the tolerance policy. Internal to python/src.
//
// Every function takes arrays with trailing axes that hold one item ((3,) vector or angles,
// (4,) quaternion, (3, 3) matrix, () scalar) and any leading batch axes; the batch axes of the
// arguments broadcast against each other as NumPy's do. A rotation argument is a matrix when its
// last two axes are (3, 3), else a quaternion when its last axis is 4 (x, y, z, w unless
// scalar_first=True), and results come back in the argument's form. Rotations given as input
// go through the module's tolerance policy (rotation_input.hpp). docs/python.md, "Toolkit".

#include <pybind11/numpy.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/batch/batch.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {

/// The output of a toolkit function: a new array of the plan's batch shape + `core`, or `out`
/// checked as NumPy's out= (docs/python.md, "out="), sharing no memory with any argument.
template <class T>
py::array_t<T> output_for(const py::object& out, const Plan& p, std::vector<py::ssize_t> core) {
  std::vector<const Input*> ins;
  for (const auto& a : p.args) ins.push_back(&a.in);
  return make_output<T>(out, p.out_shape(std::move(core)), ins);
}

/// Argument k's element count for the batch calls: n, or 1 when it is broadcast (stride 0).
inline std::size_t count_of(const Plan& p, std::size_t k) {
  return p.args[k].stride == 0 ? 1 : p.count;
}

/// The engine's input check for rotations in the form `rep` under the policy: matrices by
/// rotation_tolerance (when the policy checks), quaternions unit to rounding (unit_tolerance,
/// kQuaternionUnitTolerance: those are used as they are). A refused element makes the count
/// non-zero, and the function then takes its checked path (messages, normalisation,
/// orthonormalisation) for the whole call.
template <class T, class O = batch::BatchOptions>
O engine_checks(Rep rep, const RotationPolicy& pol) {
  O o;
  if (rep == Rep::matrix) {
    if (pol.check) o.rotation_tolerance = static_cast<double>(pol.tolerance<T>());
  } else {
    o.unit_tolerance = static_cast<double>(kQuaternionUnitTolerance<T>);
  }
  return o;
}

}  // namespace gimbal::python
