#pragma once
// Everything in gimbal's ops layer (above convert): small angles, composition, distances,
// interpolation, kinematics, orientation series (docs/series.md), Lie groups and poses
// (docs/poses.md). docs/toolkit.md documents the rotation functions.

#include "gimbal/ops/align_vectors.hpp"
#include "gimbal/ops/angular_velocity.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/pose_interpolation.hpp"
#include "gimbal/ops/pose_screw.hpp"
#include "gimbal/ops/pose_series.hpp"
#include "gimbal/ops/rotation_spline.hpp"
#include "gimbal/ops/se3.hpp"
#include "gimbal/ops/series_status.hpp"
#include "gimbal/ops/skew.hpp"
#include "gimbal/ops/slerp.hpp"
#include "gimbal/ops/small_angle.hpp"
#include "gimbal/ops/so3.hpp"
