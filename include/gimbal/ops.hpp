#pragma once
// Everything in gimbal's ops layer (above convert): small angles, composition, distances,
// interpolation, kinematics. docs/toolkit.md documents each function.

#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/skew.hpp"
#include "gimbal/ops/slerp.hpp"
#include "gimbal/ops/small_angle.hpp"
