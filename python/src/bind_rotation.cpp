// Private helpers of the SciPy-compatible classes (python/gimbal/_rotation.py and its
// neighbours): the few quaternion operations whose result SciPy defines with the sign kept as it
// comes, where the public functions return the canonical sign (w >= 0), the one-pass
// normalisation of from_quat, and modified Rodrigues parameters, which gimbal has no other
// compiled form of. Each is a loop over the scalar core (gimbal/core/quaternion.hpp,
// gimbal/ops/compose.hpp) or a formula cited where it is written, with the GIL released. Arguments
// are C-contiguous float64 (N, 4) arrays, x, y, z, w, as the classes store them; the classes do the
// shape handling and broadcasting.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "gimbal/batch/batch.hpp"
#include "gimbal/batch/pose.hpp"
#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/ops/align_vectors.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/rotation_spline.hpp"
#include "output_cache.hpp"

namespace gimbal::python {
namespace {

namespace py = pybind11;
using QArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A new output array (output_cache.hpp).
QArray new_rows(const std::vector<py::ssize_t>& shape) {
  return output_cache::new_array<double, py::array::c_style | py::array::forcecast>(shape);
}

std::size_t rows(const QArray& q, const char* name) {
  if (q.ndim() != 2 || q.shape(1) != 4)
    throw py::value_error(std::string(name) + ": expected shape (N, 4)");
  return static_cast<std::size_t>(q.shape(0));
}

Quatd load(const double* p) { return Quatd::from(QuaternionOrder::xyzw, p); }

// |q|^2 in [kNormSqMin, kNormSqMax]: the plain sqrt of the sum of squares is exact to rounding
// there (no term underflows by more than eps relative, none overflows), and it is bit for bit
// detail::scaled_norm's fast path (the same sum in the same order), so Quaternion::normalized
// and this loop agree to rounding. Rows outside (zero, tiny, huge, NaN, Inf) take the scalar
// path.
constexpr double kNormSqMin = 1e-290;
constexpr double kNormSqMax = 1e290;

/// q / |q| row by row, x, y, z, w in (w, x, y, z with scalar_first) and x, y, z, w out, in one
/// pass the compiler vectorises (branch-free; the rows outside the fast range are redone by
/// Quaternion::normalized afterwards). A zero row raises SciPy's message; a NaN or infinite
/// component raises gimbal's (SciPy would carry the NaN on).
QArray normalize_py(const QArray& q, bool scalar_first) {
  const std::size_t n = rows(q, "quat");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  const std::size_t ix = scalar_first ? 1 : 0, iw = scalar_first ? 0 : 3;
  std::size_t bad = n;
  bool zero = false;
  {
    py::gil_scoped_release release;
    bool any_outside = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 4 * i;
      const double x = p[ix], y = p[ix + 1], z = p[ix + 2], w = p[iw];
      const double ss = w * w + x * x + y * y + z * z;  // scaled_norm's order (w, x, y, z)
      any_outside |= !(ss >= kNormSqMin && ss <= kNormSqMax);
      // one division a row, then four products: within 2 ulp of the correctly rounded
      // quotients q / |q|, at a quarter of the divisions
      const double inv_norm = 1.0 / std::sqrt(ss);
      double* r = o + 4 * i;
      r[0] = x * inv_norm;
      r[1] = y * inv_norm;
      r[2] = z * inv_norm;
      r[3] = w * inv_norm;
    }
    for (std::size_t i = 0; any_outside && i < n; ++i) {
      const double* p = in + 4 * i;
      const double x = p[ix], y = p[ix + 1], z = p[ix + 2], w = p[iw];
      const double ss = w * w + x * x + y * y + z * z;
      if (ss >= kNormSqMin && ss <= kNormSqMax) continue;
      if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(w))) {
        bad = i;
        break;
      }
      const Quatd a = Quatd::from_wxyz(w, x, y, z);
      if (a.norm() == 0) {
        bad = i;
        zero = true;
        break;
      }
      a.normalized().store(QuaternionOrder::xyzw, o + 4 * i);
    }
  }
  if (bad != n) {
    if (zero) throw py::value_error("Found zero norm quaternions in `quat`.");
    throw py::value_error("quat: non-finite value at index " + std::to_string(bad) +
                          " (gimbal refuses NaN and Inf rotations)");
  }
  return out;
}

/// Modified Rodrigues parameters p (N, 3) -> unit quaternions (N, 4), x, y, z, w:
/// q = (2 p, 1 - |p|^2) / (1 + |p|^2) (M. D. Shuster, "A survey of attitude representations",
/// J. Astronautical Sciences 41(4), 1993, eq. 253), SciPy's Rotation.from_mrp. Any finite p is a
/// rotation (|p| > 1 the longer way round, w < 0, as SciPy); NaN and Inf raise ValueError.
QArray from_mrp_py(const QArray& mrp) {
  if (mrp.ndim() != 2 || mrp.shape(1) != 3) throw py::value_error("mrp: expected shape (N, 3)");
  const std::size_t n = static_cast<std::size_t>(mrp.shape(0));
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = mrp.data();
  double* o = out.mutable_data();
  bool finite = true;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 3 * i;
      const double p2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
      finite &= p2 <= std::numeric_limits<double>::max();  // false for NaN and Inf
      const double d = 1 + p2;
      double* r = o + 4 * i;
      r[0] = 2 * p[0] / d;
      r[1] = 2 * p[1] / d;
      r[2] = 2 * p[2] / d;
      r[3] = (1 - p2) / d;
    }
  }
  if (!finite)
    throw py::value_error(
        "mrp: a NaN or infinite value, or a vector longer than 1e154 (gimbal refuses them)");
  return out;
}

/// Unit quaternions (N, 4) -> modified Rodrigues parameters (N, 3) of the shorter rotation,
/// |p| <= 1: p = s v / (1 + s w) with s = sign(w) (+1 at w = 0), written v / (s + w), which is
/// the same number (s = +-1 makes both exact rewritings); SciPy's Rotation.as_mrp.
QArray as_mrp_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 4 * i;
      const double d = (p[3] < 0 ? -1.0 : 1.0) + p[3];
      double* r = o + 3 * i;
      r[0] = p[0] / d;
      r[1] = p[1] / d;
      r[2] = p[2] / d;
    }
  }
  return out;
}

/// The Hamilton product p * q, normalised, sign as it comes (SciPy's Rotation.__mul__). The row
/// counts are equal, or one of them is 1 (used for every row of the other).
QArray compose_py(const QArray& p, const QArray& q) {
  const std::size_t np = rows(p, "p"), nq = rows(q, "q");
  if (np != nq && np != 1 && nq != 1) throw py::value_error("p, q: row counts do not broadcast");
  const std::size_t n = np == 1 ? nq : np;
  const std::size_t sp = np == 1 ? 0 : 4, sq = nq == 1 ? 0 : 4;
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* a = p.data();
  const double* b = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i)
      compose(load(a + sp * i), load(b + sq * i))
          .normalized()
          .store(QuaternionOrder::xyzw, o + 4 * i);
  }
  return out;
}

/// The conjugate (the inverse of a unit quaternion), sign of w kept (SciPy's Rotation.inv).
QArray inverse_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    // inverse(q) = q.conjugate() (ops/compose.hpp), w's sign kept as SciPy keeps it: the batch
    // kernel flips the sign bits of x, y, z on two streams, below a NumPy copy's time. The
    // stored quaternions are finite (the constructors check), so nothing is counted.
    py::gil_scoped_release release;
    static_cast<void>(batch::conjugate_quaternions(in, n, QuaternionOrder::xyzw, o));
  }
  return out;
}

/// A copy of (N, 4) rows of finite numbers (the stored quaternions; the rows of 4x4 poses) through
/// the batch copy: two prefetched streams, non-temporal stores, into the output buffer.
QArray copy_rows4_py(const QArray& a) {
  const std::size_t n = rows(a, "a");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = a.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    static_cast<void>(batch::copy_quaternions(in, n, o));
  }
  return out;
}

/// The stored quaternions (N, 4), x, y, z, w, written out in one pass: with the canonical sign
/// (Quaternion::canonical: w >= 0, at w == 0 the first non-zero of x, y, z positive, SciPy's
/// as_quat(canonical=True) rule) when asked, w first with scalar_first.
QArray as_quat_py(const QArray& q, bool canonical, bool scalar_first) {
  const std::size_t n = rows(q, "quat");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  const std::size_t ox = scalar_first ? 1 : 0, ow = scalar_first ? 0 : 3;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 4 * i;
      const double x = p[0], y = p[1], z = p[2], w = p[3];
      // Quaternion::canonical's rule, with & and | in place of && and || so that the loop
      // has no branch (the compiler turns the sign into a select).
      const bool flip =
          canonical &
          ((w < 0) | ((w == 0) & ((x < 0) | ((x == 0) & ((y < 0) | ((y == 0) & (z < 0)))))));
      const double s = flip ? -1.0 : 1.0;
      double* r = o + 4 * i;
      r[ox] = s * x;
      r[ox + 1] = s * y;
      r[ox + 2] = s * z;
      r[ow] = s * w;
    }
  }
  return out;
}

/// Rotation vectors, norm in [0, pi] (convert/axis_angle.hpp to_rotation_vector), radians or
/// degrees (the factor applied once at the edge): Rotation.as_rotvec for stored unit
/// quaternions, without the toolkit's argument plan and input check.
QArray rotvec_py(const QArray& q, bool degrees) {
  const std::size_t n = rows(q, "quat");
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3d r = to_rotation_vector(load(in + 4 * i)).vector();
      for (int c = 0; c < 3; ++c) o[3 * i + c] = degrees ? rad_to_deg(r[c]) : r[c];
    }
  }
  return out;
}

Vec3d load3(const double* p) { return Vec3d{{p[0], p[1], p[2]}}; }

/// from_davenport for K (1 to 3) unit axes (K, 3) shared by all rows and angles (N, K): the
/// product of the rotations about the axes (gimbal's axis-angle quaternion, canonical sign),
/// the later ones applied after (extrinsic) or before (intrinsic) the earlier ones, each
/// product normalised, as the NumPy path of python/gimbal/_rotation.py composes them.
QArray from_davenport_py(const QArray& axes, const QArray& angles, bool extrinsic, bool degrees) {
  if (axes.ndim() != 2 || axes.shape(1) != 3 || axes.shape(0) < 1 || axes.shape(0) > 3)
    throw py::value_error("axes: expected shape (K, 3), K in 1..3");
  const std::size_t k_axes = static_cast<std::size_t>(axes.shape(0));
  if (angles.ndim() != 2 || static_cast<std::size_t>(angles.shape(1)) != k_axes)
    throw py::value_error("angles: expected shape (N, K)");
  const std::size_t n = static_cast<std::size_t>(angles.shape(0));
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* ax = axes.data();
  const double* an = angles.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      Quatd q = Quatd::identity();
      for (std::size_t k = 0; k < k_axes; ++k) {
        const double angle = an[k_axes * i + k];
        const Quatd qk =
            to_quaternion(AxisAngled{load3(ax + 3 * k), degrees ? deg_to_rad(angle) : angle});
        q = (extrinsic ? compose(qk, q) : compose(q, qk)).normalized();
      }
      q.store(QuaternionOrder::xyzw, o + 4 * i);
    }
  }
  return out;
}

/// Python's float modulo (the sign of the divisor), which the NumPy path's wrap uses.
double python_mod(double a, double b) {
  double r = std::fmod(a, b);
  if (r != 0 && ((r < 0) != (b < 0))) r += b;
  return r;
}

/// as_davenport for unit quaternions (N, 4) and three unit axes (3, 3), the first and second
/// and the second and third orthogonal: Bernardes and Viollet, "Quaternion to Euler angles
/// conversion: A direct, general and computationally efficient method", PLoS ONE 17(11), 2022
/// (docs/references.md [8]), the steps of python/gimbal/_davenport.py (SciPy's) for one row at a
/// time. Angles (N, 3) in (-pi, pi], radians or degrees; at a singular middle angle (within
/// 1e-7 rad of 0 or pi, SciPy's threshold) the third angle is 0 and the first carries the
/// combination.
QArray as_davenport_py(const QArray& q, const QArray& axes, bool extrinsic, bool degrees) {
  const std::size_t n = rows(q, "quat");
  if (axes.ndim() != 2 || axes.shape(0) != 3 || axes.shape(1) != 3)
    throw py::value_error("axes: expected shape (3, 3)");
  constexpr double kSingular = 1e-7;  // SciPy's threshold for the middle angle
  constexpr double kPi = 3.141592653589793;
  Vec3d n1 = load3(axes.data()), n2 = load3(axes.data() + 3), n3 = load3(axes.data() + 6);
  if (!extrinsic) std::swap(n1, n3);  // an intrinsic sequence is the reversed extrinsic one
  Vec3d n_cross = cross(n1, n2);
  double lamb = std::atan2(dot(n3, n_cross), dot(n3, n1));
  const bool flip = lamb < 0;  // the other solution set, to match as_euler's ranges
  if (flip) {
    n2 = -n2;
    lamb = -lamb;
    n_cross = -n_cross;
  }
  const double sl = std::sin(lamb / 2);
  const Quatd quat_lamb = Quatd::from_wxyz(std::cos(lamb / 2), sl * n2[0], sl * n2[1], sl * n2[2]);
  const std::size_t first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const Quatd t = compose(quat_lamb, load(in + 4 * i)).normalized();
      const Vec3d v = t.vec();
      const double a = t.w(), b = dot(v, n1), c = dot(v, n2), d = dot(v, n_cross);
      const double half_sum = std::atan2(b, a), half_diff = std::atan2(d, c);
      std::array<double, 3> ang{0.0, 2 * std::atan2(std::hypot(c, d), std::hypot(a, b)), 0.0};
      const bool case1 = std::abs(ang[1]) <= kSingular;
      const bool case2 = std::abs(ang[1] - kPi) <= kSingular;
      if (case1 || case2) {
        ang[0] = case1 ? 2 * half_sum : 2 * half_diff * (extrinsic ? -1 : 1);
      } else {
        ang[first] = half_sum - half_diff;
        ang[third] = half_sum + half_diff;
      }
      ang[1] -= lamb;
      for (double& x : ang) x = python_mod(x + kPi, 2 * kPi) - kPi;
      if (flip) ang[1] = -ang[1];
      for (std::size_t c3 = 0; c3 < 3; ++c3)
        o[3 * i + c3] = degrees ? rad_to_deg(ang[c3]) : ang[c3];
    }
  }
  return out;
}

/// The end cubic of a rotation spline beyond its knots (SciPy's RotationSpline extrapolates
/// its first and last segments): r(s) = a s^3 + b s^2 + c s for the rows a, b, c of `coeff`
/// (3, 3) at the offsets s (M,) from the segment's first knot, and (order 0) r itself, (order 1)
/// the body angular rate J(r) r', (order 2) the body angular acceleration J(r) r'' plus the
/// term non-linear in r' (gimbal/ops/rotation_spline.hpp, header comment), (M, 3).
QArray spline_end_py(const QArray& coeff, const QArray& s, int order) {
  if (coeff.ndim() != 2 || coeff.shape(0) != 3 || coeff.shape(1) != 3)
    throw py::value_error("coeff: expected shape (3, 3)");
  if (order < 0 || order > 2) throw py::value_error("order: 0, 1 or 2");
  const std::size_t m = static_cast<std::size_t>(s.size());
  const Vec3d a = load3(coeff.data()), b = load3(coeff.data() + 3), c = load3(coeff.data() + 6);
  QArray out = new_rows({static_cast<py::ssize_t>(m), py::ssize_t{3}});
  const double* t = s.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < m; ++i) {
      const double x = t[i];
      const Vec3d r = x * (x * (x * a + b) + c);  // Horner
      Vec3d v = r;
      if (order > 0) {
        const Vec3d rd = x * (3.0 * x * a + 2.0 * b) + c;
        if (order == 1) {
          v = detail::rate_from_rotvec_dot(r, rd);
        } else {
          const Vec3d rdd = 6.0 * x * a + 2.0 * b;
          v = detail::rate_from_rotvec_dot(r, rdd) + detail::acceleration_nonlinear(r, rd);
        }
      }
      for (int k = 0; k < 3; ++k) o[3 * i + static_cast<std::size_t>(k)] = v[k];
    }
  }
  return out;
}

/// The rigid transforms [I t; 0 0 0 1] (N, 4, 4) of translations t (N, 3), written in one pass
/// over the new memory (RigidTransform.from_translation: no rotation to convert, so no call of
/// the pose functions; NumPy's fill and column assignment are two passes).
constexpr std::array<double, 16> kIdentity4{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

/// n identity poses (n, 4, 4), one compiled pass into the output buffer (np.tile's result,
/// without its intermediate arrays).
QArray pose_identity_py(py::ssize_t n) {
  if (n < 0) throw py::value_error("n: expected a count >= 0");
  QArray out = new_rows({n, py::ssize_t{4}, py::ssize_t{4}});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) std::copy(kIdentity4.begin(), kIdentity4.end(), o + 16 * i);
  }
  return out;
}

/// The translations (N, 3) of poses (N, 4, 4): one compiled gather into the output buffer.
QArray translation_of_pose_py(const QArray& m) {
  if (m.ndim() != 3 || m.shape(1) != 4 || m.shape(2) != 4)
    throw py::value_error("m: expected shape (N, 4, 4)");
  const std::size_t n = static_cast<std::size_t>(m.shape(0));
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  const double* in = m.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 16 * i;
      o[3 * i] = p[3];
      o[3 * i + 1] = p[7];
      o[3 * i + 2] = p[11];
    }
  }
  return out;
}

QArray pose_of_translation_py(const QArray& t) {
  if (t.ndim() != 2 || t.shape(1) != 3) throw py::value_error("t: expected shape (N, 3)");
  const std::size_t n = static_cast<std::size_t>(t.shape(0));
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}, py::ssize_t{4}});
  const double* in = t.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 3 * i;
      double* m = o + 16 * i;
      std::copy(kIdentity4.begin(), kIdentity4.end(), m);
      m[3] = p[0];
      m[7] = p[1];
      m[11] = p[2];
    }
  }
  return out;
}

/// [R(q) 0; 0 0 0 1] (N, 4, 4) of the class's unit quaternions (N, 4), x y z w: one compiled
/// pass (batch::poses_from_quaternions without a translation).
QArray pose_of_quaternion_py(const QArray& q) {
  if (q.ndim() != 2 || q.shape(1) != 4) throw py::value_error("q: expected shape (N, 4)");
  const std::size_t n = static_cast<std::size_t>(q.shape(0));
  QArray out = new_rows({static_cast<py::ssize_t>(n), py::ssize_t{4}, py::ssize_t{4}});
  std::size_t bad;
  {
    py::gil_scoped_release release;
    bad = batch::poses_from_quaternions(nullptr, q.data(), n, batch::QuaternionOrder::xyzw,
                                        out.mutable_data());
  }
  if (bad != 0) throw py::value_error("q: a quaternion is not finite");
  return out;
}

/// The shortest-arc rotation taking the direction of b onto that of a (SciPy's align_vectors
/// with one pair), as gimbal's align_vectors aligns a primary pair: the half-angle arc, then a
/// second arc from the rotated b to a, which takes the error back to rounding near a half turn.
py::array_t<double> shortest_arc_py(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
  if (a.size() != 3 || b.size() != 3) throw py::value_error("a, b: expected shape (3,)");
  const Vec3d va{{a.data()[0], a.data()[1], a.data()[2]}};
  const Vec3d vb{{b.data()[0], b.data()[1], b.data()[2]}};
  const Vec3d k = (1.0 / norm(va)) * va;
  const Vec3d u = (1.0 / norm(vb)) * vb;
  const Quatd r0 = detail::shortest_arc(u, k);
  const Quatd r1 = (detail::shortest_arc(rotate(r0, u), k) * r0).normalized().canonical();
  py::array_t<double> out(4);
  r1.store(QuaternionOrder::xyzw, out.mutable_data());
  return out;
}

}  // namespace

void bind_rotation(py::module_& m) {
  m.def("_rot_normalize", &normalize_py,
        "_rot_normalize(q, scalar_first) -> ndarray\n\nPrivate (gimbal.Rotation): (N, 4) x, y, "
        "z, w (w, x, y, z with scalar_first) divided by their norms, x, y, z, w out; zero or "
        "non-finite rows raise ValueError.",
        py::arg("q"), py::arg("scalar_first") = false);
  m.def("_rot_from_mrp", &from_mrp_py,
        "_rot_from_mrp(p) -> ndarray\n\nPrivate (gimbal.Rotation.from_mrp): unit quaternions "
        "(N, 4) of modified Rodrigues parameters (N, 3).",
        py::arg("p"));
  m.def("_rot_as_mrp", &as_mrp_py,
        "_rot_as_mrp(q) -> ndarray\n\nPrivate (gimbal.Rotation.as_mrp): modified Rodrigues "
        "parameters (N, 3) of (N, 4) unit quaternions, the shorter rotation (norm <= 1).",
        py::arg("q"));
  m.def("_rot_compose", &compose_py,
        "_rot_compose(p, q) -> ndarray\n\nPrivate (gimbal.Rotation.__mul__): the normalised "
        "Hamilton products p * q of (N, 4) or (1, 4) rows, sign as it comes.",
        py::arg("p"), py::arg("q"));
  m.def("_rot_inverse", &inverse_py,
        "_rot_inverse(q) -> ndarray\n\nPrivate (gimbal.Rotation.inv): the conjugates, w's sign "
        "kept.",
        py::arg("q"));
  m.def("_copy_rows4", &copy_rows4_py,
        "_copy_rows4(a) -> ndarray\n\nPrivate (gimbal.Rotation.as_quat, RigidTransform."
        "as_matrix, from 4 MiB): a copy of (N, 4) rows of finite numbers, below the time of "
        "NumPy's copy (NaN rows for non-finite ones).",
        py::arg("a"));
  m.def("_rot_as_quat", &as_quat_py,
        "_rot_as_quat(q, canonical, scalar_first) -> ndarray\n\nPrivate (gimbal.Rotation."
        "as_quat): the (N, 4) quaternions, with w >= 0 (at w == 0 the first non-zero of x, y, z "
        "positive) when canonical, w first when scalar_first.",
        py::arg("q"), py::arg("canonical"), py::arg("scalar_first"));
  m.def("_rot_as_rotvec", &rotvec_py,
        "_rot_as_rotvec(q, degrees) -> ndarray\n\nPrivate (gimbal.Rotation.as_rotvec): rotation "
        "vectors (N, 3) of (N, 4) unit quaternions, norm in [0, pi].",
        py::arg("q"), py::arg("degrees"));
  m.def("_rot_from_davenport", &from_davenport_py,
        "_rot_from_davenport(axes, angles, extrinsic, degrees) -> ndarray\n\nPrivate "
        "(gimbal.Rotation.from_davenport): (N, 4) quaternions of (N, K) angles about K unit axes.",
        py::arg("axes"), py::arg("angles"), py::arg("extrinsic"), py::arg("degrees"));
  m.def("_rot_as_davenport", &as_davenport_py,
        "_rot_as_davenport(q, axes, extrinsic, degrees) -> ndarray\n\nPrivate "
        "(gimbal.Rotation.as_davenport): (N, 3) angles about three unit axes (3, 3).",
        py::arg("q"), py::arg("axes"), py::arg("extrinsic"), py::arg("degrees"));
  m.def("_rot_spline_end", &spline_end_py,
        "_rot_spline_end(coeff, s, order) -> ndarray\n\nPrivate (gimbal.RotationSpline beyond "
        "its knots): the rotation vector (order 0), body rate (1) or acceleration (2), (M, 3), "
        "of the cubic with rows a, b, c of coeff at offsets s.",
        py::arg("coeff"), py::arg("s"), py::arg("order"));
  m.def("_rt_translation", &translation_of_pose_py,
        "_rt_translation(m) -> ndarray\n\nPrivate (gimbal.RigidTransform.translation): the "
        "translations (N, 3) of poses (N, 4, 4).",
        py::arg("m"));
  m.def("_rt_identity", &pose_identity_py,
        "_rt_identity(n) -> ndarray\n\nPrivate (gimbal.RigidTransform.identity): n identity "
        "poses (n, 4, 4).",
        py::arg("n"));
  m.def("_rt_from_translation", &pose_of_translation_py,
        "_rt_from_translation(t) -> ndarray\n\nPrivate (gimbal.RigidTransform.from_translation): "
        "[I t; 0 0 0 1] (N, 4, 4) of translations (N, 3).",
        py::arg("t"));
  m.def("_rt_from_quat", &pose_of_quaternion_py,
        "_rt_from_quat(q) -> ndarray\n\nPrivate (gimbal.RigidTransform.from_rotation): "
        "[R(q) 0; 0 0 0 1] (N, 4, 4) of unit quaternions (N, 4), x y z w.",
        py::arg("q"));
  m.def("_rot_shortest_arc", &shortest_arc_py,
        "_rot_shortest_arc(a, b) -> ndarray\n\nPrivate (gimbal.Rotation.align_vectors with one "
        "pair): the shortest-arc quaternion taking the direction of b onto that of a.",
        py::arg("a"), py::arg("b"));
}

}  // namespace gimbal::python
