// Change of frame conventions (convert/frame_change.hpp): basis changes against a construction
// from the letters alone and against the published maps of Unity's ROS-TCP-Connector, mavros,
// OpenCV/OpenGL and Blender's glTF exporter; rotations, quaternions, Euler angles and poses;
// round trips; the handedness refusals; the ecosystem presets against their own formulas.
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/frame_change.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal_test/frames.hpp"
#include "gimbal_test/support.hpp"

using namespace gimbal;
using gimbal::test::frobenius_ld;
using gimbal::test::quat_distance;

namespace {

constexpr double kHalf = 0.70710678118654752440;  // sqrt(1/2)

FrameConvention frame(const char* s) {
  const auto f = FrameConvention::parse(s);
  EXPECT_TRUE(f.has_value()) << s;
  return f.value_or(FrameConvention{});
}
FramePair pair(const char* s) {
  const auto p = FramePair::parse(s);
  EXPECT_TRUE(p.has_value()) << s << ": " << frame_pair_parse_error(s);
  return p.value_or(FramePair{});
}

using gimbal::test::enu_vector;

/// C(i, j) = (axis i of `to`) . (axis j of `from`): the coordinates in `to` of from's axes.
Mat3d basis_from_letters(const std::string& from, const std::string& to) {
  Mat3d C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C(i, j) = dot(enu_vector(to[static_cast<std::size_t>(i)]),
                    enu_vector(from[static_cast<std::size_t>(j)]));
  return C;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> v;
  for (const FramePreset& p : frame_presets()) v.emplace_back(p.name);
  return v;
}

/// tf2's Quaternion::setRPY (tf2/LinearMath/Quaternion.h, references [25]) as written there,
/// returned x y z w; mavros's quaternion_from_rpy is the same formula (via Eigen AngleAxis).
std::array<double, 4> tf2_set_rpy(double roll, double pitch, double yaw) {
  const double hy = yaw * 0.5, hp = pitch * 0.5, hr = roll * 0.5;
  const double cy = std::cos(hy), sy = std::sin(hy), cp = std::cos(hp), sp = std::sin(hp),
               cr = std::cos(hr), sr = std::sin(hr);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

Quatd xyzw(const std::array<double, 4>& a) { return Quatd::from_xyzw(a[0], a[1], a[2], a[3]); }

template <class T>
double max_abs_diff(const Vec3<T>& a, const Vec3<T>& b) {
  double m = 0;
  for (int i = 0; i < 3; ++i) m = std::fmax(m, std::abs(double(a[i]) - double(b[i])));
  return m;
}

}  // namespace

// ---- basis changes -------------------------------------------------------------------------

TEST(BasisChange, EveryPresetPairMatchesTheLetters) {
  for (const std::string& a : preset_names())
    for (const std::string& b : preset_names()) {
      const FrameConvention fa = frame(a.c_str()), fb = frame(b.c_str());
      const Mat3d C = basis_change<double>(fa, fb);
      EXPECT_EQ(C, basis_from_letters(fa.letters_name(), fb.letters_name())) << a << "->" << b;
      EXPECT_EQ(determinant(C), double(fa.handedness() * fb.handedness())) << a << "->" << b;
      EXPECT_EQ(C.transpose() * C, Mat3d::identity()) << a << "->" << b;
      EXPECT_EQ(basis_change<double>(fb, fa), C.transpose()) << a << "->" << b;
      EXPECT_EQ(basis_change<float>(fa, fb), test::cast_matrix<float>(C)) << a << "->" << b;
    }
}

TEST(BasisChange, EveryLetterSetAgainstFlu) {
  // All 48 body conventions, against FLU both ways.
  const char* kLines[3][2] = {{"F", "B"}, {"L", "R"}, {"U", "D"}};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      std::string l;
      for (int i = 0; i < 3; ++i) l += kLines[p[i]][(s >> i) & 1];
      const FrameConvention f = frame(l.c_str());
      EXPECT_EQ(basis_change<double>(frame("flu"), f), basis_from_letters("FLU", l)) << l;
      EXPECT_EQ(basis_change<double>(f, frame("flu")), basis_from_letters(l, "FLU")) << l;
    }
}

TEST(BasisChange, ClosedFormsOfThePublishedPairs) {
  // ENU -> NED: (x, y, z) -> (y, x, -z); mavros frame_tf.cpp (references [24]) applies
  // NED_ENU_REFLECTION_XY (swap x, y) then NED_ENU_REFLECTION_Z (negate z).
  EXPECT_EQ(basis_change<double>(frame("enu"), frame("ned")),
            Mat3d::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1));
  // FLU -> FRD (mavros's AIRCRAFT_BASELINK: a rotation by pi about x): diag(1, -1, -1).
  EXPECT_EQ(basis_change<double>(frame("flu"), frame("frd")),
            Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
  // OpenCV -> OpenGL camera (references [17], [18]): diag(1, -1, -1).
  EXPECT_EQ(basis_change<double>(frame("opencv"), frame("opengl")),
            Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
  // ROS (FLU) -> Unity (RUF), ROS-TCP-Connector FLU.ConvertToRUF (references [23]):
  // (x, y, z) -> (-y, z, x); and back, ConvertFromRUF: (x, y, z) -> (z, -x, y).
  EXPECT_EQ(basis_change<double>(frame("flu"), frame("unity")),
            Mat3d::from_rows(0, -1, 0, 0, 0, 1, 1, 0, 0));
  EXPECT_EQ(basis_change<double>(frame("unity"), frame("flu")),
            Mat3d::from_rows(0, 0, 1, -1, 0, 0, 0, 1, 0));
  // ENU -> Unity, the connector's ENU.ConvertToRUF: (x, y, z) -> (x, z, y) (east = Unity x,
  // north = Unity z: forward is north).
  EXPECT_EQ(basis_change<double>(frame("enu"), frame("unity")),
            Mat3d::from_rows(1, 0, 0, 0, 0, 1, 0, 1, 0));
  // Blender -> glTF, the exporter's Y-up conversion (references [21]): (x, y, z) -> (x, z, -y).
  EXPECT_EQ(basis_change<double>(frame("blender"), frame("gltf")),
            Mat3d::from_rows(1, 0, 0, 0, 0, 1, 0, -1, 0));
  // ROS body -> ROS optical frame (REP 103, references [15]): x = -y, y = -z, z = x.
  EXPECT_EQ(basis_change<double>(frame("flu"), frame("rdf")),
            Mat3d::from_rows(0, -1, 0, 0, 0, -1, 1, 0, 0));
  // Unity -> Unreal: Unreal x = forward = Unity z, y = right = Unity x, z = up = Unity y.
  EXPECT_EQ(basis_change<double>(frame("unity"), frame("unreal")),
            Mat3d::from_rows(0, 0, 1, 1, 0, 0, 0, 1, 0));
}

// ---- rotations, quaternions, poses ---------------------------------------------------------

namespace {

std::vector<std::pair<std::string, std::string>> consistent_pairs() {
  // Every world:body pair of presets with the same handedness, as from and to.
  std::vector<std::string> v;
  for (const std::string& w : preset_names())
    for (const std::string& b : preset_names())
      if (frame(w.c_str()).handedness() == frame(b.c_str()).handedness()) v.push_back(w + ":" + b);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < v.size(); i += 7)
    for (std::size_t j = 0; j < v.size(); j += 5) out.emplace_back(v[i], v[j]);
  return out;
}

}  // namespace

template <class T>
class FrameChangeTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FrameChangeTyped, Scalars);

TYPED_TEST(FrameChangeTyped, RotationMapsTheSameVectorsInTheNewFrames) {
  // R maps body coordinates v_b to world coordinates R v_b; in the new frames the same vector
  // has body coordinates C_b v_b and world coordinates C_w R v_b, so R' (C_b v_b) = C_w (R v_b).
  using T = TypeParam;
  const T tol = sizeof(T) == 8 ? T(1e-14) : T(1e-5);
  std::mt19937_64 rng(test::test_seed());
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& [from, to] : consistent_pairs()) {
    const auto c = frame_change<T>(pair(from.c_str()), pair(to.c_str()));
    ASSERT_TRUE(c) << from << " -> " << to << ": " << c.reason();
    const Mat3<T> R = test::random_rotation<T>(rng);
    const Mat3<T> R2 = change_frame(c, R);
    EXPECT_TRUE(is_rotation(R2)) << from << " -> " << to;
    const Vec3<T> v{{T(u(rng)), T(u(rng)), T(u(rng))}};
    EXPECT_LE(max_abs_diff(R2 * (c.body * v), c.world * (R * v)), tol) << from << " -> " << to;
    // Back again: exact, since C has entries 0 and +-1.
    const auto back = frame_change<T>(pair(to.c_str()), pair(from.c_str()));
    EXPECT_EQ(change_frame(back, R2), R) << from << " -> " << to;
  }
}

TYPED_TEST(FrameChangeTyped, QuaternionAgreesWithTheMatrixAndIsLinear) {
  using T = TypeParam;
  const T tol = sizeof(T) == 8 ? T(1e-15) : T(1e-6);
  std::mt19937_64 rng(test::test_seed() + 1);
  for (const auto& [from, to] : consistent_pairs()) {
    const auto c = frame_change<T>(pair(from.c_str()), pair(to.c_str()));
    for (int k = 0; k < 4; ++k) {
      const Quaternion<T> q = test::random_quaternion<T>(rng);
      const Quaternion<T> q2 = change_frame(c, q);
      EXPECT_LE(frobenius_ld(to_matrix(q2), change_frame(c, to_matrix(q))), 4 * tol)
          << from << " -> " << to;
      EXPECT_LE(std::abs(q2.norm() - T(1)), tol) << from << " -> " << to;
      // Linear: -q -> -q'.
      const Quaternion<T> mq = Quaternion<T>::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z());
      const Quaternion<T> mq2 = change_frame(c, mq);
      EXPECT_EQ(mq2.to_wxyz()[0], -q2.to_wxyz()[0]);
      // Round trip to rounding, up to sign: q_D of a half turn D (w = 0) is its own reverse
      // and q_D q_D = -1, so the way back can return -q (mavros's NED_ENU_Q does the same).
      const auto back = frame_change<T>(pair(to.c_str()), pair(from.c_str()));
      const Quaternion<T> q3 = change_frame(back, q2);
      EXPECT_LE(quat_distance(q3, q), 4 * tol) << from << " -> " << to;
      const Mat3<T> D = c.world * c.body.transpose();
      if (D == Mat3<T>::identity()) {
        EXPECT_EQ(q3, q) << from << " -> " << to;
      }
    }
  }
}

TYPED_TEST(FrameChangeTyped, HardCasesIdentityAndHalfTurns) {
  using T = TypeParam;
  const T tol = sizeof(T) == 8 ? T(1e-15) : T(1e-6);
  // Identity stays the identity when world and body change alike (FLU:FLU -> RUF:RUF; not
  // ros -> unity, whose worlds ENU and RUF differ from the bodies' FLU and RUF).
  const auto c = frame_change<T>(pair("flu"), pair("unity"));
  const Quaternion<T> i2 = change_frame(c, Quaternion<T>::identity());
  EXPECT_EQ(i2, Quaternion<T>::identity());
  // Half turns about each axis (w = 0): the matrix path agrees and the angle stays pi.
  for (int a = 0; a < 3; ++a) {
    T v[3] = {0, 0, 0};
    v[a] = 1;
    const Quaternion<T> q = Quaternion<T>::from_wxyz(0, v[0], v[1], v[2]);
    const Quaternion<T> q2 = change_frame(c, q);
    EXPECT_EQ(q2.w(), T(0));
    EXPECT_LE(frobenius_ld(to_matrix(q2), change_frame(c, to_matrix(q))), tol);
  }
  // Different world and body changes: ENU:FLU -> NED:FLU is not a conjugation.
  const auto d = frame_change<T>(pair("enu:flu"), pair("ned:flu"));
  const Quaternion<T> q = Quaternion<T>::from_wxyz(0, 0, 0, 1);
  EXPECT_LE(frobenius_ld(to_matrix(change_frame(d, q)), change_frame(d, to_matrix(q))), tol);
}

TYPED_TEST(FrameChangeTyped, PoseMovesPointsConsistently) {
  using T = TypeParam;
  const T tol = sizeof(T) == 8 ? T(1e-14) : T(2e-5);
  std::mt19937_64 rng(test::test_seed() + 2);
  std::uniform_real_distribution<double> u(-3, 3);
  for (const auto& [from, to] : consistent_pairs()) {
    const auto c = frame_change<T>(pair(from.c_str()), pair(to.c_str()));
    const Pose<T> P(test::random_rotation<T>(rng), Vec3<T>{{T(u(rng)), T(u(rng)), T(u(rng))}});
    const Pose<T> P2 = change_frame(c, P);
    const Vec3<T> p{{T(u(rng)), T(u(rng)), T(u(rng))}};
    // The same body point lands on the same world point.
    EXPECT_LE(max_abs_diff(P2.apply_point(c.body * p), c.world * P.apply_point(p)), tol)
        << from << " -> " << to;
    EXPECT_EQ(P2.translation(), change_frame_vector(c, P.translation()));
    const auto back = frame_change<T>(pair(to.c_str()), pair(from.c_str()));
    EXPECT_EQ(change_frame(back, P2), P) << from << " -> " << to;
  }
}

// ---- handedness ----------------------------------------------------------------------------

TEST(FrameChangeHandedness, BothSidesFlippingIsARotation) {
  // ENU:FLU (right-handed) -> Unity:Unity (left-handed): det C_w = det C_b = -1.
  const auto c = frame_change<double>(pair("enu:flu"), pair("unity"));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(determinant(c.world), -1.0);
  EXPECT_EQ(determinant(c.body), -1.0);
  std::mt19937_64 rng(test::test_seed() + 3);
  const Mat3d R = test::random_rotation<double>(rng);
  EXPECT_NEAR(determinant(change_frame(c, R)), 1.0, 1e-14);
}

TEST(FrameChangeHandedness, MixedPairsAreRefusedWithTheReason) {
  const auto a = frame_change<double>(pair("unity:flu"), pair("enu:flu"));
  EXPECT_FALSE(a);
  EXPECT_EQ(a.defect, FrameChangeDefect::from_mixed_handedness);
  EXPECT_NE(std::string(a.reason()).find("source frames mix handedness"), std::string::npos);
  const auto b = frame_change<double>(pair("enu:flu"), pair("enu:unity"));
  EXPECT_FALSE(b);
  EXPECT_EQ(b.defect, FrameChangeDefect::to_mixed_handedness);
  EXPECT_NE(std::string(b.reason()).find("would be a reflection"), std::string::npos);
  EXPECT_FALSE(pair("enu:unreal").same_handedness());
  EXPECT_TRUE(pair("unreal:unity").same_handedness());
  EXPECT_EQ(std::string(frame_change<double>(pair("ros"), pair("px4")).reason()), "");
}

// ---- published rules -----------------------------------------------------------------------

TEST(EcosystemRules, UnityRosTcpConnectorVectorsAndQuaternions) {
  // ROS-TCP-Connector ROSGeometry FLU (references [23]):
  //   ConvertToRUF(Vector3 v)    = (-v.y, v.z, v.x)
  //   ConvertToRUF(Quaternion q) = (-q.y, q.z, q.x, -q.w)     (x y z w)
  //   ConvertFromRUF(Vector3 v)  = (v.z, -v.x, v.y)
  //   ConvertFromRUF(Quaternion q) = (q.z, -q.x, q.y, -q.w)
  const auto to_unity = frame_change<double>(pair("flu"), pair("unity"));
  const auto to_ros = frame_change<double>(pair("unity"), pair("flu"));
  std::mt19937_64 rng(test::test_seed() + 4);
  for (int k = 0; k < 50; ++k) {
    const Vec3d v{{0.3 * k - 7, 1.5 - 0.1 * k, 0.01 * k * k}};
    EXPECT_EQ(change_frame_vector(to_unity, v), (Vec3d{{-v[1], v[2], v[0]}}));
    EXPECT_EQ(change_frame_vector(to_ros, v), (Vec3d{{v[2], -v[0], v[1]}}));
    const Quatd q = test::random_quaternion<double>(rng);
    const Quatd qu = change_frame(to_unity, q);
    const Quatd connector_u = Quatd::from_xyzw(-q.y(), q.z(), q.x(), -q.w());
    // The same rotation; gimbal keeps w (the sign rule), the connector negates all four.
    EXPECT_LE(quat_distance(qu, connector_u), 1e-16);
    EXPECT_EQ(qu.w(), q.w());
    const Quatd qr = change_frame(to_ros, q);
    EXPECT_LE(quat_distance(qr, Quatd::from_xyzw(q.z(), -q.x(), q.y(), -q.w())), 1e-16);
  }
}

TEST(EcosystemRules, UnityRosTcpConnectorWorldFrames) {
  // ROS-TCP-Connector ROSGeometry (references [23]) with GeometryCompass.UnityZAxisDirection =
  // North (Unity z is north):
  //   ENU.ConvertToRUF(v) = (v.x, v.z, v.y);  ENU.ConvertToRUF(q) = k_NinetyYaw * (-q.y, q.z, q.x,
  //   -q.w) NED.ConvertToRUF(v) = (v.y, -v.z, v.x); NED.ConvertToRUF(q) = (q.y, -q.z, q.x, -q.w)
  // with k_NinetyYaw = Quaternion.Euler(0, 90, 0) = (0, sin 45, 0, cos 45) (x y z w). The
  // connector's ENU and NED classes are world:body pairs ENU:FLU and NED:FRD, Unity RUF:RUF.
  const auto ros = frame_change<double>(pair("enu:flu"), pair("unity"));
  const auto px4 = frame_change<double>(pair("ned:frd"), pair("unity"));
  const Quatd ninety_yaw = Quatd::from_xyzw(0, kHalf, 0, kHalf);
  std::mt19937_64 rng(test::test_seed() + 15);
  for (int k = 0; k < 50; ++k) {
    const Vec3d v{{0.5 * k - 3, 2.0 - 0.25 * k, 1.0 + 0.125 * k}};
    EXPECT_EQ(change_frame_vector(ros, v), (Vec3d{{v[0], v[2], v[1]}}));
    EXPECT_EQ(change_frame_vector(px4, v), (Vec3d{{v[1], -v[2], v[0]}}));
    const Quatd q = test::random_quaternion<double>(rng);
    const Quatd enu_connector = ninety_yaw * Quatd::from_xyzw(-q.y(), q.z(), q.x(), -q.w());
    EXPECT_LE(quat_distance(change_frame(ros, q), enu_connector), 4e-16);
    EXPECT_LE(quat_distance(change_frame(px4, q), Quatd::from_xyzw(q.y(), -q.z(), q.x(), -q.w())),
              1e-16);
  }
}

TEST(EcosystemRules, MavrosEnuNedAndBaselinkAircraft) {
  // mavros frame_tf.cpp (references [24]):
  //   NED_ENU_Q = quaternion_from_rpy(pi, 0, pi/2); AIRCRAFT_BASELINK_Q = quaternion_from_rpy(pi,
  //   0, 0) transform_orientation_enu_ned(q)           = NED_ENU_Q * q
  //   transform_orientation_baselink_aircraft(q) = q * AIRCRAFT_BASELINK_Q
  // so the attitude of an FRD body in NED from an FLU body in ENU is NED_ENU_Q * q * AB_Q.
  const double pi = kPi<double>;
  const Quatd ned_enu = xyzw(tf2_set_rpy(pi, 0, pi / 2));
  const Quatd aircraft_baselink = xyzw(tf2_set_rpy(pi, 0, 0));
  const auto world_only = frame_change<double>(pair("enu:flu"), pair("ned:flu"));
  const auto body_only = frame_change<double>(pair("enu:flu"), pair("enu:frd"));
  const auto both = frame_change<double>(pair("ros"), pair("px4"));
  std::mt19937_64 rng(test::test_seed() + 5);
  for (int k = 0; k < 100; ++k) {
    const Quatd q = test::random_quaternion<double>(rng);
    EXPECT_LE(quat_distance(change_frame(world_only, q), ned_enu * q), 1e-15);
    EXPECT_LE(quat_distance(change_frame(body_only, q), q * aircraft_baselink), 1e-15);
    EXPECT_LE(quat_distance(change_frame(both, q), ned_enu * q * aircraft_baselink), 1e-15);
  }
  // The vector rule: ENU -> NED is (y, x, -z) (transform_static_frame).
  EXPECT_EQ(change_frame_vector(both, Vec3d{{1, 2, 3}}), (Vec3d{{2, 1, -3}}));
}

TEST(EcosystemRules, OpenCvToOpenGlCameraPose) {
  // A camera pose world_from_cam in any world: the OpenGL camera is the OpenCV camera with y
  // and z negated (references [17], [18]), so R' = R diag(1, -1, -1) and t is unchanged.
  std::mt19937_64 rng(test::test_seed() + 6);
  const Mat3d R = test::random_rotation<double>(rng);
  const Posed P(R, Vec3d{{1, -2, 3}});
  const auto c = frame_change<double>(pair("enu:opencv"), pair("enu:opengl"));
  const Posed P2 = change_frame(c, P);
  const Mat3d flip = Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1);
  EXPECT_EQ(P2.rotation(), R * flip);
  EXPECT_EQ(P2.translation(), P.translation());
}

TEST(EcosystemRules, BlenderToGltfPoseAxisSwap) {
  // Blender's glTF exporter, Y up (references [21]): locations (x, y, z) -> (x, z, -y);
  // rotations (w, x, y, z) -> (w, x, z, -y) (convert_swizzle_rotation); both sides right-handed.
  std::mt19937_64 rng(test::test_seed() + 7);
  const auto c = frame_change<double>(pair("blender"), pair("gltf"));
  for (int k = 0; k < 20; ++k) {
    const Quatd q = test::random_quaternion<double>(rng);
    const Posed P(to_matrix(q), Vec3d{{0.5 * k, -1.0, 2.0 - k}});
    const Posed P2 = change_frame(c, P);
    const Vec3d t = P.translation();
    EXPECT_EQ(P2.translation(), (Vec3d{{t[0], t[2], -t[1]}}));
    const Quatd q2 = change_frame(c, q);
    const Quatd swizzle = Quatd::from_wxyz(q.w(), q.x(), q.z(), -q.y());
    EXPECT_EQ(q2, swizzle);
    EXPECT_LE(frobenius_ld(P2.rotation(), to_matrix(swizzle)), 1e-15);
  }
}

// ---- Euler angles and the ecosystem presets ------------------------------------------------

TEST(EcosystemPresets, RosRpyIsTf2SetRpy) {
  // Test vector from tf2's formula: setRPY(0, 0, pi/2) = (0, 0, sqrt(1/2), sqrt(1/2)).
  const Ecosystem& ros = *find_ecosystem("ros");
  EXPECT_EQ(ros.quaternion_order, QuaternionOrder::xyzw);
  const double pi = kPi<double>;
  const Quatd q0 = to_quaternion(ecosystem_euler<double>(ros, {0, 0, pi / 2}));
  EXPECT_LE(quat_distance(q0, Quatd::from_xyzw(0, 0, kHalf, kHalf)), 2.3e-16);
  std::mt19937_64 rng(test::test_seed() + 8);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (int k = 0; k < 200; ++k) {
    const double r = u(rng), p = u(rng) / 2, y = u(rng);
    const Quatd q = to_quaternion(ecosystem_euler<double>(ros, {r, p, y}));
    EXPECT_LE(quat_distance(q, xyzw(tf2_set_rpy(r, p, y))), 4e-16);
    const auto n = ecosystem_numbers(ros, to_matrix(q));
    EXPECT_NEAR(n[0], r, 1e-12);
    EXPECT_NEAR(n[1], p, 1e-12);
    EXPECT_NEAR(n[2], y, 1e-12);
  }
}

TEST(EcosystemPresets, Px4EulerIsMatrixLibrary321) {
  // PX4 matrix/Quaternion.hpp, Quaternion(const Euler&) (references [16]): w x y z with
  //   w = cphi ctheta cpsi + sphi stheta spsi,  x = sphi ctheta cpsi - cphi stheta spsi,
  //   y = cphi stheta cpsi + sphi ctheta spsi,  z = cphi ctheta spsi - sphi stheta cpsi
  // of the half angles; Euler(phi, theta, psi) = roll, pitch, yaw.
  const Ecosystem& px4 = *find_ecosystem("px4");
  EXPECT_EQ(px4.quaternion_order, QuaternionOrder::wxyz);
  std::mt19937_64 rng(test::test_seed() + 9);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (int k = 0; k < 200; ++k) {
    const double phi = u(rng), theta = u(rng) / 2, psi = u(rng);
    const double cp = std::cos(phi / 2), sp = std::sin(phi / 2), ct = std::cos(theta / 2),
                 st = std::sin(theta / 2), cs = std::cos(psi / 2), ss = std::sin(psi / 2);
    const Quatd expected =
        Quatd::from_wxyz(cp * ct * cs + sp * st * ss, sp * ct * cs - cp * st * ss,
                         cp * st * cs + sp * ct * ss, cp * ct * ss - sp * st * cs);
    EXPECT_LE(
        quat_distance(to_quaternion(ecosystem_euler<double>(px4, {phi, theta, psi})), expected),
        4e-16);
  }
}

TEST(EcosystemPresets, UnityQuaternionEulerIsZThenXThenY) {
  // Unity's Quaternion.Euler(x, y, z) (references [19]): "z degrees around the z axis, x degrees
  // around the x axis, and y degrees around the y axis" in that order, about the fixed axes:
  // = AngleAxis(y, up) * AngleAxis(x, right) * AngleAxis(z, forward). Unity's quaternion math
  // is Hamilton's in its own (left-handed) coordinates.
  const Ecosystem& unity = *find_ecosystem("unity");
  EXPECT_TRUE(unity.degrees);
  auto angle_axis = [](double deg, Axis a) { return quaternion_about(a, deg_to_rad(deg)); };
  std::mt19937_64 rng(test::test_seed() + 10);
  std::uniform_real_distribution<double> u(-180, 180);
  for (int k = 0; k < 200; ++k) {
    const double x = u(rng) / 2, y = u(rng), z = u(rng);
    const Quatd expected = angle_axis(y, Axis::y) * angle_axis(x, Axis::x) * angle_axis(z, Axis::z);
    const Quatd q = to_quaternion(ecosystem_euler<double>(unity, {x, y, z}));
    EXPECT_LE(quat_distance(q, expected), 4e-16);
    const auto n = ecosystem_numbers(unity, to_matrix(q));
    EXPECT_NEAR(n[0], x, 1e-10);
    EXPECT_NEAR(n[1], y, 1e-10);
    EXPECT_NEAR(n[2], z, 1e-10);
  }
  // Documented behaviour: Euler(0, 90, 0) * forward = right; Euler(90, 0, 0) * forward = down.
  const Vec3d fwd{{0, 0, 1}};
  const Vec3d r1 = to_matrix(ecosystem_euler<double>(unity, {0, 90, 0})) * fwd;
  const Vec3d r2 = to_matrix(ecosystem_euler<double>(unity, {90, 0, 0})) * fwd;
  EXPECT_LE(max_abs_diff(r1, Vec3d{{1, 0, 0}}), 1e-15);
  EXPECT_LE(max_abs_diff(r2, Vec3d{{0, -1, 0}}), 1e-15);
  // Gimbal lock (x = +-90): the numbers may move between y and z, the rotation may not.
  for (const double x : {90.0, -90.0}) {
    const Mat3d R = to_matrix(ecosystem_euler<double>(unity, {x, 30, 20}));
    const auto n = ecosystem_numbers(unity, R);
    EXPECT_NEAR(n[0], x, 1e-6);
    EXPECT_LE(frobenius_ld(to_matrix(ecosystem_euler<double>(unity, n)), R), 1e-15);
  }
}

TEST(EcosystemPresets, UnrealRotatorIsFRotationTranslationMatrix) {
  // Unreal's FRotationTranslationMatrix(FRotator(P, Y, R)) (references [20]), row-vector
  // convention (row i is the image of axis i), with SP = sin(pitch) and so on:
  //   row 0: CP CY,                 CP SY,                 SP
  //   row 1: SR SP CY - CR SY,      SR SP SY + CR CY,      -SR CP
  //   row 2: -(CR SP CY + SR SY),   CY SR - CR SP SY,      CR CP
  // gimbal's column-vector matrix is its transpose.
  const Ecosystem& unreal = *find_ecosystem("unreal");
  std::mt19937_64 rng(test::test_seed() + 11);
  std::uniform_real_distribution<double> u(-180, 180);
  for (int k = 0; k < 200; ++k) {
    const double roll = u(rng), pitch = u(rng) / 2, yaw = u(rng);
    const double SP = std::sin(deg_to_rad(pitch)), CP = std::cos(deg_to_rad(pitch)),
                 SY = std::sin(deg_to_rad(yaw)), CY = std::cos(deg_to_rad(yaw)),
                 SR = std::sin(deg_to_rad(roll)), CR = std::cos(deg_to_rad(roll));
    const Mat3d M =
        Mat3d::from_rows(CP * CY, CP * SY, SP, SR * SP * CY - CR * SY, SR * SP * SY + CR * CY,
                         -SR * CP, -(CR * SP * CY + SR * SY), CY * SR - CR * SP * SY, CR * CP);
    const Mat3d R = to_matrix(ecosystem_euler<double>(unreal, {roll, pitch, yaw}));
    EXPECT_LE(frobenius_ld(R, M.transpose()), 1e-15);
    const auto n = ecosystem_numbers(unreal, R);
    EXPECT_NEAR(n[0], roll, 1e-10);
    EXPECT_NEAR(n[1], pitch, 1e-10);
    EXPECT_NEAR(n[2], yaw, 1e-10);
  }
  // Yaw 90 turns forward (x) to the right (y); pitch 90 raises it to up (z).
  const Vec3d x{{1, 0, 0}};
  EXPECT_LE(
      max_abs_diff(to_matrix(ecosystem_euler<double>(unreal, {0, 0, 90})) * x, Vec3d{{0, 1, 0}}),
      1e-15);
  EXPECT_LE(
      max_abs_diff(to_matrix(ecosystem_euler<double>(unreal, {0, 90, 0})) * x, Vec3d{{0, 0, 1}}),
      1e-15);
}

TEST(EcosystemPresets, BlenderXyzIsEulToMat3) {
  // Blender's eul_to_mat3 (BLI math_rotation, references [21]) for rotation_mode 'XYZ', written
  // column-major there (mat[col][row]) with i, j, h the x, y, z angles: row 0 = (cj ch,
  // sj si ch - ci sh, sj ci ch + si sh), row 1 = (cj sh, sj si sh + ci ch, sj ci sh - si ch),
  // row 2 = (-sj, cj si, cj ci).
  const Ecosystem& blender = *find_ecosystem("blender");
  std::mt19937_64 rng(test::test_seed() + 12);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (int k = 0; k < 100; ++k) {
    const double i = u(rng), j = u(rng) / 2, h = u(rng);
    const double ci = std::cos(i), si = std::sin(i), cj = std::cos(j), sj = std::sin(j),
                 ch = std::cos(h), sh = std::sin(h);
    const Mat3d M =
        Mat3d::from_rows(cj * ch, sj * si * ch - ci * sh, sj * ci * ch + si * sh, cj * sh,
                         sj * si * sh + ci * ch, sj * ci * sh - si * ch, -sj, cj * si, cj * ci);
    EXPECT_LE(frobenius_ld(to_matrix(ecosystem_euler<double>(blender, {i, j, h})), M), 1e-15);
  }
}

TEST(EcosystemPresets, RosRpyToPx4ClosedForm) {
  // The well-known ENU/FLU -> NED/FRD attitude relation: roll stays, pitch changes sign, yaw
  // becomes pi/2 - yaw (a heading measured from north, clockwise). Away from gimbal lock.
  const Ecosystem &ros = *find_ecosystem("ros"), &px4 = *find_ecosystem("px4");
  const auto c = frame_change<double>(pair("ros"), pair("px4"));
  std::mt19937_64 rng(test::test_seed() + 13);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 100; ++k) {
    const double r = 2 * u(rng), p = u(rng), y = 2 * u(rng);
    const Mat3d R = to_matrix(ecosystem_euler<double>(ros, {r, p, y}));
    const auto n = ecosystem_numbers(px4, change_frame(c, R));
    EXPECT_NEAR(n[0], r, 1e-12);
    EXPECT_NEAR(n[1], -p, 1e-12);
    EXPECT_LE(test::angle_distance(n[2], kPi<double> / 2 - y), 1e-12);
    // And through the Euler overload in PX4's convention.
    const auto e = change_frame(c, ecosystem_euler<double>(ros, {r, p, y}), px4.convention);
    EXPECT_LE(test::angle_distance(e.first, kPi<double> / 2 - y), 1e-12);
  }
}

TEST(EcosystemPresets, RosYawToUnityYaw) {
  // Through ROS-TCP-Connector's ENU map (Unity z = north, x = east): a level body with ROS yaw
  // psi (from east, counter-clockwise) has Unity y = 90 - psi degrees (from north, clockwise).
  const Ecosystem &ros = *find_ecosystem("ros"), &unity = *find_ecosystem("unity");
  const auto c = frame_change<double>(pair("ros"), pair("unity"));
  for (const double yaw_deg : {-170.0, -90.0, 0.0, 30.0, 90.0, 120.0}) {
    const Mat3d R = to_matrix(ecosystem_euler<double>(ros, {0, 0, deg_to_rad(yaw_deg)}));
    const auto n = ecosystem_numbers(unity, change_frame(c, R));
    EXPECT_NEAR(n[0], 0, 1e-12);
    EXPECT_LE(test::angle_distance(deg_to_rad(n[1]), deg_to_rad(90 - yaw_deg)), 1e-12);
    EXPECT_NEAR(n[2], 0, 1e-12);
  }
}

TEST(EcosystemPresets, FloatRoundTrips) {
  std::mt19937_64 rng(test::test_seed() + 14);
  for (const Ecosystem& e : ecosystem_presets()) {
    std::uniform_real_distribution<float> u(-1.4f, 1.4f);
    for (int k = 0; k < 50; ++k) {
      const float s = e.degrees ? 57.29578f : 1.0f;
      const std::array<float, 3> a{u(rng) * s, u(rng) * s, u(rng) * s};
      const Mat3f R = to_matrix(ecosystem_euler<float>(e, a));
      const auto n = ecosystem_numbers(e, R);
      EXPECT_LE(frobenius_ld(to_matrix(ecosystem_euler<float>(e, n)), R), 2e-6) << e.name;
    }
  }
}

// ---- parsing pairs -------------------------------------------------------------------------

TEST(FramePairParse, FormsAndRefusals) {
  EXPECT_EQ(pair("enu:flu").name(), "ENU:FLU");
  EXPECT_EQ(pair("ros").name(), "ENU:FLU");
  EXPECT_EQ(pair("px4").name(), "NED:FRD");
  EXPECT_EQ(pair("unity").name(), "RUF:RUF");
  EXPECT_EQ(pair("NED:frd").name(), "NED:FRD");
  EXPECT_EQ(pair("rdf").name(), "RDF:RDF");
  const struct {
    const char* text;
    const char* expect;
  } kBad[] = {{"enu:ffu", "body frame 'ffu': +x and +y ('f', 'f') lie on the same line"},
              {"eqa:flu", "world frame 'eqa': unknown letter 'q'"},
              {"enu:", "the body frame is empty"},
              {":flu", "the world frame is empty"},
              {"enu:flu:frd", "more than one ':'"},
              {"FEU", "mixes body letters"},
              {"marsframe", "not 9 characters"}};
  for (const auto& b : kBad) {
    EXPECT_FALSE(FramePair::parse(b.text).has_value()) << b.text;
    const std::string e = frame_pair_parse_error(b.text);
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.text << ": " << e;
    EXPECT_NE(e.find("world:body"), std::string::npos) << e;
    EXPECT_NE(e.find("ros px4 unity unreal blender"), std::string::npos) << e;
  }
  EXPECT_EQ(frame_pair_parse_error("enu:flu"), "");
}
