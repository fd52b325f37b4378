// The API contract of docs/guarantees.md, "How failure is reported": which functions are
// noexcept (checked at compile time) and how RotationCheck converts to bool. That every
// value-returning function of the public headers is [[nodiscard]] is checked by
// scripts/lint.sh (a clang-query matcher, with a self-test).

#include <string>
#include <type_traits>
#include <vector>

#if GIMBAL_TEST_BATCH
#include "gimbal/batch/batch.hpp"
#endif
#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

// ---- noexcept: every scalar conversion and check, in double and float ----------------------
#define GIMBAL_M std::declval<const Mat3<T>&>()
#define GIMBAL_Q std::declval<const Quaternion<T>&>()
#define GIMBAL_E std::declval<const EulerAngles<T>&>()
#define GIMBAL_AA std::declval<const AxisAngle<T>&>()
#define GIMBAL_V std::declval<const Vec3<T>&>()
#define GIMBAL_C std::declval<const Convention&>()
#define GIMBAL_X std::declval<T>()
template <class T>
constexpr bool scalar_api_is_noexcept() {
  return noexcept(to_matrix(GIMBAL_E))&& noexcept(to_euler(GIMBAL_M, GIMBAL_C))&& noexcept(to_euler(GIMBAL_M, GIMBAL_C, EulerOptions<T>{}))&& noexcept(to_euler(GIMBAL_Q, GIMBAL_C))&& noexcept(to_euler_nearest(GIMBAL_M, GIMBAL_E))&& noexcept(to_quaternion(GIMBAL_M))&& noexcept(to_quaternion(GIMBAL_E))&& noexcept(to_matrix(GIMBAL_Q))&& noexcept(to_quaternion(GIMBAL_AA))&& noexcept(to_axis_angle(GIMBAL_Q))&& noexcept(to_axis_angle(GIMBAL_M))&& noexcept(to_matrix(GIMBAL_AA))&& noexcept(
      to_quaternion(RotationVector(GIMBAL_V)))&& noexcept(to_matrix(RotationVector(GIMBAL_V)))&& noexcept(to_rotation_vector(GIMBAL_Q)
                                                                                                              .vector())&& noexcept(to_rotation_vector(GIMBAL_M)
                                                                                                                                        .vector())&& noexcept(is_rotation(GIMBAL_M))&& noexcept(nearest_rotation(GIMBAL_M))&& noexcept(orthonormalize(GIMBAL_M))&& noexcept(wrap_angle(GIMBAL_X))&& noexcept(unwrap_near(GIMBAL_X,
                                                                                                                                                                                                                                                                                                                         GIMBAL_X))&& noexcept(deg_to_rad(GIMBAL_X))&& noexcept(rad_to_deg(GIMBAL_X))&& noexcept(GIMBAL_Q
                                                                                                                                                                                                                                                                                                                                                                                                                     .normalized())&& noexcept(GIMBAL_Q
                                                                                                                                                                                                                                                                                                                                                                                                                                                   .canonical())&& noexcept(GIMBAL_Q * GIMBAL_Q)&& noexcept(rotate(GIMBAL_Q, GIMBAL_V))&& noexcept(determinant(GIMBAL_M))&& noexcept(frobenius_distance(GIMBAL_M,
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                        GIMBAL_M))&& noexcept(Rx(GIMBAL_X))&& noexcept(rotation_about(Axis::x, GIMBAL_X))&& noexcept(is_rotation(GIMBAL_M)
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                         .reason())&& noexcept(static_cast<bool>(is_rotation(GIMBAL_M)));
}
#undef GIMBAL_M
#undef GIMBAL_Q
#undef GIMBAL_E
#undef GIMBAL_AA
#undef GIMBAL_V
#undef GIMBAL_C
#undef GIMBAL_X
static_assert(scalar_api_is_noexcept<double>(), "scalar API (double) must be noexcept");
static_assert(scalar_api_is_noexcept<float>(), "scalar API (float) must be noexcept");
static_assert(noexcept(Convention::parse(std::string_view())), "Convention::parse is noexcept");

// Not noexcept, by design: they allocate (std::string, std::vector) or, for batch, may start
// threads (std::system_error) and allocate; they report bad input by value (NaN), not by throwing.
static_assert(!noexcept(std::declval<Convention>().name()));
static_assert(!noexcept(all_conventions()));
static_assert(!noexcept(valid_convention_names()));
#if GIMBAL_TEST_BATCH
static_assert(!noexcept(batch::matrix_to_euler(static_cast<const double*>(nullptr), 0, Convention{},
                                               static_cast<double*>(nullptr))));
#endif

// RotationCheck: explicit bool, so `bool ok = is_rotation(M);` does not compile while
// `if (!is_rotation(M))` does; the check cannot be mistaken for a number or a matrix.
static_assert(std::is_constructible_v<bool, RotationCheck<double>>);
static_assert(!std::is_convertible_v<RotationCheck<double>, bool>);
static_assert(!std::is_convertible_v<RotationCheck<float>, bool>);
// An optional, not a default value: a bad convention string cannot pass for ZYX.
static_assert(std::is_same_v<decltype(Convention::parse("")), std::optional<Convention>>);

// The run-time half of the same contract: the conversion is the defect test.
TEST(GuaranteesApi, RotationCheckConvertsToBool) {
  EXPECT_TRUE(static_cast<bool>(is_rotation(Mat3d::identity())));
  EXPECT_FALSE(static_cast<bool>(is_rotation(2.0 * Mat3d::identity())));
  EXPECT_TRUE(scalar_api_is_noexcept<double>());
}

}  // namespace
}  // namespace gimbal::test
