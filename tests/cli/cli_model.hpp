#pragma once
// What `gimbal convert` must print, computed here from gimbal's scalar functions following the
// table in docs/cli.md ("Which library function computes what"), and the test rotations.

#include <random>
#include <string>
#include <vector>

#include "gimbal/gimbal.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {

enum class Kind { matrix, euler, quat_wxyz, quat_xyzw, axisangle, rotvec };

struct TestRep {
  std::string name;  ///< as passed to --from / --to
  Kind kind;
  Convention conv{};
};

/// Every REP, Euler in several conventions: intrinsic and extrinsic, Tait-Bryan and proper,
/// and the transforms3d and preset spellings.
inline std::vector<TestRep> all_test_reps() {
  std::vector<TestRep> reps{{"matrix", Kind::matrix},
                            {"quat", Kind::quat_wxyz},
                            {"quat:xyzw", Kind::quat_xyzw},
                            {"axisangle", Kind::axisangle},
                            {"rotvec", Kind::rotvec}};
  for (const char* c : {"ZYX", "XYZ", "zyx", "xzy", "ZXZ", "yxy", "rzyx", "sxyz", "rpy", "ypr"})
    reps.push_back({std::string("euler:") + c, Kind::euler, *Convention::parse(c)});
  return reps;
}

/// The rotations every conversion is tried on: random ones and the hard cases (identity,
/// 180-degree turns, exact and near gimbal lock of ZYX and ZXZ, angles at +-pi).
inline std::vector<Mat3d> test_rotations() {
  std::mt19937_64 rng(test_seed());
  std::vector<Mat3d> out;
  for (int i = 0; i < 24; ++i) out.push_back(random_rotation<double>(rng));
  out.push_back(Mat3d::identity());
  out.push_back(Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
  out.push_back(Mat3d::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1));
  out.push_back(Mat3d::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1));
  out.push_back(Mat3d::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1));  // pi about (1,1,0)/sqrt 2
  const Convention zyx = Convention::zyx_intrinsic(), zxz = *Convention::parse("ZXZ");
  for (LD offset : {0.0L, 1e-15L, -1e-8L, 1e-3L})
    for (const Convention& c : {zyx, zxz})
      for (LD pole : poles(c))
        out.push_back(exact_matrix<double>(EulerAngles<LD>{c, 0.7L, pole + offset, -2.1L}));
  out.push_back(exact_matrix<double>(
      EulerAngles<LD>{zyx, 3.141592653589793238L, 0.3L, -3.141592653589793238L}));
  return out;
}

/// The rotation as the CLI reads a row of `rep`: matrix and quaternion, each from the library
/// function that starts from the input representation.
struct ModelRotation {
  Mat3d R;
  Quatd q;
};

inline ModelRotation model_read(const TestRep& rep, const std::vector<double>& v, bool deg) {
  const auto a = [&](double x) { return deg ? deg_to_rad(x) : x; };
  switch (rep.kind) {
    case Kind::matrix: {
      const Mat3d M = Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
      return {M, to_quaternion(M)};
    }
    case Kind::euler: {
      const EulerAnglesd e{rep.conv, a(v[0]), a(v[1]), a(v[2])};
      return {to_matrix(e), to_quaternion(e)};
    }
    case Kind::quat_wxyz:
    case Kind::quat_xyzw: {
      const Quatd raw = rep.kind == Kind::quat_wxyz ? Quatd::from_wxyz(v[0], v[1], v[2], v[3])
                                                    : Quatd::from_xyzw(v[0], v[1], v[2], v[3]);
      const Quatd q = raw.normalized().canonical();
      return {to_matrix(q), q};
    }
    case Kind::axisangle: {
      const Quatd q = to_quaternion(AxisAngled{Vec3d{{v[0], v[1], v[2]}}, a(v[3])});
      return {to_matrix(q), q};
    }
    case Kind::rotvec: {
      const Quatd q = to_quaternion(RotationVector(Vec3d{{a(v[0]), a(v[1]), a(v[2])}}));
      return {to_matrix(q), q};
    }
  }
  return {};
}

/// The numbers `rep` writes for `m` (angles in degrees when `deg`).
inline std::vector<double> model_write(const TestRep& rep, const ModelRotation& m, bool deg,
                                       LockSplit split = LockSplit::third_zero) {
  const auto a = [&](double x) { return deg ? rad_to_deg(x) : x; };
  switch (rep.kind) {
    case Kind::matrix:
      return std::vector<double>(m.R.m.begin(), m.R.m.end());
    case Kind::euler: {
      EulerOptions<double> o;
      o.split = split;
      const auto e = to_euler(m.R, rep.conv, o).angles;
      return {a(e.first), a(e.second), a(e.third)};
    }
    case Kind::quat_wxyz: {
      const auto q = m.q.to_wxyz();
      return {q[0], q[1], q[2], q[3]};
    }
    case Kind::quat_xyzw: {
      const auto q = m.q.to_xyzw();
      return {q[0], q[1], q[2], q[3]};
    }
    case Kind::axisangle: {
      const AxisAngled aa = to_axis_angle(m.q);
      return {aa.axis[0], aa.axis[1], aa.axis[2], a(aa.angle)};
    }
    case Kind::rotvec: {
      const Vec3d r = to_rotation_vector(m.q).vector();
      return {a(r[0]), a(r[1]), a(r[2])};
    }
  }
  return {};
}

/// Which output values are angles (compared modulo a full turn).
inline std::vector<bool> angle_slots(const TestRep& rep) {
  switch (rep.kind) {
    case Kind::euler:
      return {true, true, true};
    case Kind::axisangle:
      return {false, false, false, true};
    case Kind::matrix:
      return std::vector<bool>(9, false);
    case Kind::rotvec:
      return {false, false, false};
    default:
      return {false, false, false, false};
  }
}

/// The input row of `rep` for the rotation R (built with the library, written exactly).
inline std::vector<double> input_values(const TestRep& rep, const Mat3d& R, bool deg) {
  return model_write(rep, ModelRotation{R, to_quaternion(R)}, deg);
}

}  // namespace gimbal::test
