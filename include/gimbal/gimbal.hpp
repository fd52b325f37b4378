#pragma once
// Everything in gimbal's header-only core, in layer order (core <- convert <- ops).
// gimbal/eigen.hpp (needs Eigen) and gimbal/batch/batch.hpp (compiled) are included separately.

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_series.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/axis.hpp"
#include "gimbal/core/axis_angle.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/literals.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal/core/scalar.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops.hpp"
