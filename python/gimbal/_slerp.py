"""gimbal.Slerp and gimbal.RotationSpline: SciPy's classes of the same names on gimbal's
compiled code (the Rotation products and rotation vectors of gimbal.Rotation; the compiled
spline of gimbal/ops/rotation_spline.hpp, docs/series.md)."""

from __future__ import annotations

import numpy as np

from . import _gimbal
from ._rotation import Rotation


class Slerp:
    """Slerp(times, rotations)

    Spherical linear interpolation of the rotations (a Rotation of N >= 2) at strictly increasing
    times, SciPy's Slerp: slerp(t) is a Rotation, rotations[k] * exp(alpha log(rotations[k]^-1
    rotations[k+1])) with alpha = (t - times[k]) / (times[k+1] - times[k]), t in [times[0],
    times[-1]]."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) <= 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        if rotations._quat.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        times = np.asarray(times, dtype=np.float64)
        if times.ndim != 1:
            raise ValueError(
                "Expected times to be specified in a 1 dimensional array, got "
                f"{times.ndim} dimensions."
            )
        if times.shape[0] != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {times.shape[0]} timestamps."
            )
        self.times = times
        self.timedelta = np.diff(times)
        if np.any(self.timedelta <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self.rotations = rotations[:-1]
        self.rotvecs = (self.rotations.inv() * rotations[1:]).as_rotvec()

    def __call__(self, times) -> Rotation:
        """The interpolated rotations at `times` (a scalar gives a single rotation)."""
        compute_times = np.asarray(times, dtype=np.float64)
        if compute_times.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single_time = compute_times.ndim == 0
        compute_times = np.atleast_1d(compute_times)
        ind = np.searchsorted(self.times, compute_times) - 1
        ind[compute_times == self.times[0]] = 0
        if np.any((ind < 0) | (ind > len(self.rotations) - 1)):
            raise ValueError(
                f"Interpolation times must be within the range [{self.times[0]}, "
                f"{self.times[-1]}], both inclusive."
            )
        alpha = (compute_times - self.times[ind]) / self.timedelta[ind]
        result = self.rotations[ind] * Rotation.from_rotvec(self.rotvecs[ind] * alpha[:, None])
        return result[0] if single_time else result


class RotationSpline:
    """RotationSpline(times, rotations, *, scalar_first=False, tol=None)

    The cubic rotation spline through (times[i], rotations[i]) with continuous angular rate and
    acceleration (SciPy's RotationSpline, the same construction: docs/series.md), computed by
    gimbal's compiled spline. `rotations` is a gimbal.Rotation (or any object with as_quat(),
    SciPy's Rotation included): spline(t) then returns a gimbal.Rotation, as SciPy's does. Or
    gimbal's array form, (N, 4) quaternions (x, y, z, w; w first with scalar_first=True) or
    (N, 3, 3) matrices, checked against tol: spline(t) then returns quaternions (..., 4).
    spline(t, 1) and spline(t, 2) are the angular rate and acceleration (N, 3) in the body frame
    (frame="world": in the world frame). Outside [times[0], times[-1]] the SciPy form
    extrapolates the first or last segment's cubic, as SciPy does; the array form raises
    ValueError there (gimbal's series functions never extrapolate, docs/series.md)."""

    def __init__(self, times, rotations, *, scalar_first: bool = False, tol=None):
        self._scipy_form = hasattr(rotations, "as_quat") and not isinstance(rotations, np.ndarray)
        if self._scipy_form:
            if rotations.single:
                raise ValueError("`rotations` must be a sequence of rotations.")
            quat = np.asarray(rotations.as_quat())
            if quat.ndim > 2:
                raise ValueError("Rotations with more than 1 leading dimension are not supported.")
            if len(quat) == 1:
                raise ValueError("`rotations` must contain at least 2 rotations.")
            times_array = np.asarray(times, dtype=float)
            if times_array.ndim != 1:
                raise ValueError("`times` must be 1-dimensional.")
            if len(times_array) != len(quat):
                raise ValueError(
                    "Expected number of rotations to be equal to number of timestamps given, "
                    f"got {len(quat)} rotations and {len(times_array)} timestamps."
                )
            if np.any(np.diff(times_array) <= 0):
                raise ValueError("Values in `times` must be in a strictly increasing order.")
            self.rotations = rotations if isinstance(rotations, Rotation) else Rotation.from_quat(quat)
            self._spline = _gimbal.RotationSpline(times_array, quat, tol=tol)
            self._ends = None  # the end cubics, made on the first time outside the knots
        else:
            self._spline = _gimbal.RotationSpline(times, rotations, scalar_first=scalar_first, tol=tol)

    @property
    def times(self) -> np.ndarray:
        """The knot times."""
        return self._spline.times

    def __call__(self, times, order: int = 0, frame: str = "body"):
        """The rotations (order 0), angular rates (1) or accelerations (2) at `times`."""
        if order not in (0, 1, 2):
            raise ValueError("`order` must be 0, 1 or 2.")
        t = np.asarray(times, dtype=float)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        if self._scipy_form:
            knots = self._spline.times
            if t.ndim == 1 and t.size and (t.min() < knots[0] or t.max() > knots[-1]):
                return self._extrapolated(t, order, frame)
            if t.ndim == 0 and (t < knots[0] or t > knots[-1]):
                out = self._extrapolated(t[None], order, frame)
                return out[0]
        result = self._spline(t, order, frame)
        if self._scipy_form and order == 0:
            return Rotation._from_raw_quat(np.asarray(result, dtype=np.float64))
        return result

    def _end_cubics(self):
        """(knot index, coefficients a, b, c) of the first and the last segment, r(s) = a s^3 +
        b s^2 + c s with s = t - times[k]: c and 2 b are the body rate and acceleration the
        compiled spline gives at the segment's first knot (J(0) = I, and the non-linear term
        vanishes at r = 0), a what takes r(dt) to log(R_k^T R_{k+1})."""
        if self._ends is None:
            knots = self._spline.times
            ends = []
            for k in (0, len(knots) - 2):
                dt = knots[k + 1] - knots[k]
                rate = self._spline(knots[k:k + 1], 1)[0]
                accel = self._spline(knots[k:k + 1], 2)[0]
                r_k = (self.rotations[k].inv() * self.rotations[k + 1]).as_rotvec()
                b = accel / 2
                a = (r_k - b * dt**2 - rate * dt) / dt**3
                ends.append((k, np.array([a, b, rate])))
            self._ends = ends
        return self._ends

    def _extrapolated(self, t, order, frame):
        """spline(t, order, frame) for times some of which lie outside the knots: those from the
        end cubics (python/src/bind_rotation.cpp, _rot_spline_end), the others from the
        compiled spline."""
        if frame not in ("body", "world", "fixed"):
            self._spline(self._spline.times[:1], order, frame)  # gimbal's message
        knots = self._spline.times
        before, after = t < knots[0], t > knots[-1]
        inside = ~(before | after)
        quat = np.empty((t.size, 4))
        vec = np.empty((t.size, 3))
        if np.any(inside):
            quat[inside] = self._spline(t[inside], 0)
            if order:
                vec[inside] = self._spline(t[inside], order)
        for (k, coeff), mask in zip(self._end_cubics(), (before, after)):
            if not np.any(mask):
                continue
            s = np.ascontiguousarray(t[mask] - knots[k])
            rotvec = _gimbal._rot_spline_end(coeff, s, 0)
            quat[mask] = (self.rotations[k] * Rotation.from_rotvec(rotvec)).as_quat()
            if order:
                vec[mask] = _gimbal._rot_spline_end(coeff, s, order)
        rot = Rotation._from_raw_quat(quat)
        if order == 0:
            return rot
        return rot.apply(vec) if frame in ("world", "fixed") else vec
