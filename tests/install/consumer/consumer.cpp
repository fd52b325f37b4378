// A program outside the gimbal tree: the seed's ZYX example must decompose back to its angles.
#include <cmath>
#include <cstdio>

#include "gimbal/gimbal.hpp"
#ifdef GIMBAL_CONSUMER_BATCH
#include "gimbal/batch/batch.hpp"
#endif

int main() {
  using namespace gimbal;
  const EulerAnglesd e{Convention::zyx_intrinsic(), 0.3, -0.2, 0.1};  // yaw, pitch, roll
  const Mat3d R = to_matrix(e);
  // Seed's ZYX matrix, bottom row: [-sin(theta), sin(phi) cos(theta), cos(phi) cos(theta)].
  if (std::abs(R(2, 0) + std::sin(-0.2)) > 1e-15) return 1;
  const auto s = to_euler(R, *Convention::parse("ZYX"));
  if (std::abs(s.angles.first - 0.3) > 1e-15 || std::abs(s.angles.second + 0.2) > 1e-15 ||
      std::abs(s.angles.third - 0.1) > 1e-15)
    return 2;
#ifdef GIMBAL_CONSUMER_BATCH
  double batch_angles[3];
  if (gimbal::batch::matrix_to_euler(R.m.data(), 1, Convention::zyx_intrinsic(), batch_angles) != 0)
    return 4;
  if (std::abs(batch_angles[0] - 0.3) > 1e-15 || std::abs(batch_angles[1] + 0.2) > 1e-15 ||
      std::abs(batch_angles[2] - 0.1) > 1e-15)
    return 3;
  std::printf("batch(%s) ", gimbal::batch::active_target().c_str());
#endif
  std::printf("ok %.17g %.17g %.17g\n", s.angles.first, s.angles.second, s.angles.third);
  return 0;
}
