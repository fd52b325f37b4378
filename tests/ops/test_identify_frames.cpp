// identify_frames (ops/identify_frames.hpp): samples made by Eigen (the independent
// implementation) for random frame pairs, with C_w and C_b written from the letters here, are
// found with an exact fit ranked first; unrelated data finds nothing.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "gimbal/ops/identify_frames.hpp"

using namespace gimbal;

namespace {

/// Each letter in east-north-up coordinates (forward = north, left = west).
Eigen::Vector3d enu_vector(char c) {
  switch (c) {
    case 'E':
    case 'R':
      return {1, 0, 0};
    case 'W':
    case 'L':
      return {-1, 0, 0};
    case 'N':
    case 'F':
      return {0, 1, 0};
    case 'S':
    case 'B':
      return {0, -1, 0};
    case 'U':
      return {0, 0, 1};
    default:
      return {0, 0, -1};
  }
}

/// C(i, j) = (axis i of `to`) . (axis j of `from`).
Eigen::Matrix3d basis(const std::string& from, const std::string& to) {
  Eigen::Matrix3d C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C(i, j) = enu_vector(to[static_cast<std::size_t>(i)])
                    .dot(enu_vector(from[static_cast<std::size_t>(j)]));
  return C;
}

Mat3d to_gimbal(const Eigen::Matrix3d& m) {
  Mat3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  const double w = n(rng), x = n(rng), y = n(rng), z = n(rng);
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

struct PairLetters {
  const char* name;
  const char* world;
  const char* body;
};
const PairLetters kPairs[] = {{"enu:flu", "ENU", "FLU"}, {"ned:frd", "NED", "FRD"},
                              {"enu:frd", "ENU", "FRD"}, {"ned:flu", "NED", "FLU"},
                              {"unity", "RUF", "RUF"},   {"unreal", "FRU", "FRU"},
                              {"blender", "LBU", "LBU"}, {"gltf", "LUF", "LUF"},
                              {"rdf", "RDF", "RDF"},     {"rub", "RUB", "RUB"}};

}  // namespace

TEST(IdentifyFrames, HiddenFrameChangesAreFoundFirst) {
  std::mt19937_64 rng(20261217);
  std::uniform_int_distribution<int> pick(0, 9);
  int tried = 0;
  while (tried < 12) {
    const PairLetters& a = kPairs[pick(rng)];
    const PairLetters& b = kPairs[pick(rng)];
    const Eigen::Matrix3d Cw = basis(a.world, b.world), Cb = basis(a.body, b.body);
    if ((Cw - Eigen::Matrix3d::Identity()).norm() == 0 &&
        (Cb - Eigen::Matrix3d::Identity()).norm() == 0)
      continue;
    if (Cw.determinant() * Cb.determinant() < 0) continue;  // not a rotation (never here)
    ++tried;
    std::vector<IdentifySample> samples;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix3d R = random_rotation(rng);
      const Eigen::Matrix3d R2 = Cw * R * Cb.transpose();
      const Eigen::Vector3d e = R2.eulerAngles(2, 1, 0);  // R2 = Rz(e0) Ry(e1) Rx(e2)
      samples.push_back(IdentifySample::from_matrix(to_gimbal(R), {e[0], e[1], e[2]}));
    }
    const IdentifyFramesResult r = identify_frames(samples);
    ASSERT_EQ(r.plain.status, IdentifyStatus::ok) << r.plain.message;
    ASSERT_FALSE(r.matches.empty()) << a.name << " -> " << b.name;
    EXPECT_LE(r.matches.front().result.best_residual(), kIdentifyToleranceFloor)
        << a.name << " -> " << b.name;
    // The hidden change is among the exact fits, with ZYX in letter order in a fitting group.
    bool found = false;
    for (const IdentifyFrameMatch& m : r.matches) {
      if (m.result.best_residual() > kIdentifyToleranceFloor) break;
      if (!(m.change.world == to_gimbal(Cw) && m.change.body == to_gimbal(Cb))) continue;
      for (const IdentifyGroup& g : m.result.groups)
        for (const IdentifyHypothesis& h : g.members)
          found = found || (h.convention == Convention::zyx_intrinsic() && h.letter_order() &&
                            !h.transposed && h.unit == AngleUnit::radians);
    }
    EXPECT_TRUE(found) << a.name << " -> " << b.name;
  }
}

TEST(IdentifyFrames, QuaternionSamplesInBothOrders) {
  // ROS (ENU:FLU) quaternions printed x y z w; the numbers are PX4 (roll, pitch, yaw) of the
  // NED:FRD attitude, computed by Eigen.
  std::mt19937_64 rng(7);
  const Eigen::Matrix3d Cw = basis("ENU", "NED"), Cb = basis("FLU", "FRD");
  std::vector<IdentifySample> samples;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Quaterniond q(R);
    const Eigen::Vector3d e = (Cw * R * Cb.transpose()).eulerAngles(2, 1, 0);
    samples.push_back(IdentifySample::from_quaternion({q.x(), q.y(), q.z(), q.w()},
                                                      {e[2], e[1], e[0]}));  // roll pitch yaw
  }
  const IdentifyFramesResult r = identify_frames(samples);
  ASSERT_FALSE(r.matches.empty());
  bool found = false;
  for (const IdentifyFrameMatch& m : r.matches)
    if (m.change.world == to_gimbal(Cw) && m.change.body == to_gimbal(Cb))
      for (const IdentifyGroup& g : m.result.groups)
        for (const IdentifyHypothesis& h : g.members)
          found = found || (h.quaternion_order == QuaternionOrder::xyzw &&
                            h.convention.as_intrinsic() == Convention::zyx_intrinsic());
  EXPECT_TRUE(found);
  EXPECT_EQ(r.matches.front().change.from, "ENU:FLU");
  EXPECT_EQ(r.matches.front().change.to, "NED:FRD");
}

TEST(IdentifyFrames, UnrelatedDataFindsNothing) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<IdentifySample> samples;
  for (int k = 0; k < 3; ++k)
    samples.push_back(
        IdentifySample::from_matrix(to_gimbal(random_rotation(rng)), {u(rng), u(rng), u(rng)}));
  const IdentifyFramesResult r = identify_frames(samples, {}, true);
  EXPECT_FALSE(r.plain.matched());
  EXPECT_TRUE(r.matches.empty());
  EXPECT_FALSE(r.matched());
  EXPECT_EQ(r.changes_tried, 1152u - 1u);  // every (C_w, C_b) with equal det but the identity
}

TEST(IdentifyFrames, CandidateChangesAreDistinctRotations) {
  const auto presets = identify_frame_changes(false);
  EXPECT_GT(presets.size(), 40u);
  for (const IdentifyFrameChange& c : presets)
    EXPECT_EQ(determinant(c.world), determinant(c.body)) << c.from << " -> " << c.to;
  EXPECT_EQ(identify_frame_changes(true).size(), 1151u);
}
