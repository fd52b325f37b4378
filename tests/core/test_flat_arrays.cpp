// The flat-array element helpers of core/ (Mat3::from_row_major / to_row_major,
// Quaternion::from / store / to, EulerAngles::from / store) against the constructors that
// spell every component out, at unaligned addresses, with no write outside the element.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal {
namespace {

template <class T>
class FlatArrays : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(FlatArrays, Scalars);

TYPED_TEST(FlatArrays, MatrixIsRowMajor) {
  using T = TypeParam;
  // One value of padding in front: the element starts off any vector alignment.
  const std::vector<T> buf = {-7, 11, 12, 13, 21, 22, 23, 31, 32, 33, -7};
  const Mat3<T> m = Mat3<T>::from_row_major(buf.data() + 1);
  EXPECT_EQ(m, Mat3<T>::from_rows(11, 12, 13, 21, 22, 23, 31, 32, 33));
  EXPECT_EQ(m(0, 2), T(13));
  EXPECT_EQ(m(2, 0), T(31));
  std::vector<T> out(11, T(-1));
  m.to_row_major(out.data() + 1);
  EXPECT_EQ(out.front(), T(-1));
  EXPECT_EQ(out.back(), T(-1));
  for (std::size_t k = 1; k < 10; ++k) EXPECT_EQ(out[k], buf[k]) << k;
}

TYPED_TEST(FlatArrays, QuaternionOrderIsTheNamedOne) {
  using T = TypeParam;
  const std::array<T, 5> wxyz = {-7, 1, 2, 3, 4};
  const std::array<T, 5> xyzw = {-7, 2, 3, 4, 1};
  const auto ref = Quaternion<T>::from_wxyz(1, 2, 3, 4);
  EXPECT_EQ(Quaternion<T>::from(QuaternionOrder::wxyz, wxyz.data() + 1), ref);
  EXPECT_EQ(Quaternion<T>::from(QuaternionOrder::xyzw, xyzw.data() + 1), ref);
  EXPECT_EQ(ref.to(QuaternionOrder::wxyz), ref.to_wxyz());
  EXPECT_EQ(ref.to(QuaternionOrder::xyzw), ref.to_xyzw());
  for (const QuaternionOrder order : {QuaternionOrder::wxyz, QuaternionOrder::xyzw}) {
    std::array<T, 6> out{};
    out.fill(T(-1));
    ref.store(order, out.data() + 1);
    EXPECT_EQ(out[0], T(-1));
    EXPECT_EQ(out[5], T(-1));
    EXPECT_EQ(Quaternion<T>::from(order, out.data() + 1), ref);
    const auto& expected = order == QuaternionOrder::wxyz ? wxyz : xyzw;
    for (std::size_t k = 1; k < 5; ++k) EXPECT_EQ(out[k], expected[k]) << k;
  }
}

TYPED_TEST(FlatArrays, EulerAnglesKeepTheirOrderAndConvention) {
  using T = TypeParam;
  const Convention conv = *Convention::parse("zxz");
  const std::array<T, 4> a = {-7, T(0.5), T(-1.25), T(3)};
  const EulerAngles<T> e = EulerAngles<T>::from(conv, a.data() + 1);
  EXPECT_EQ(e.convention, conv);
  EXPECT_EQ(e.first, T(0.5));
  EXPECT_EQ(e.second, T(-1.25));
  EXPECT_EQ(e.third, T(3));
  std::array<T, 5> out{};
  out.fill(T(-1));
  e.store(out.data() + 1);
  EXPECT_EQ(out[0], T(-1));
  EXPECT_EQ(out[4], T(-1));
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(out[k], a[k]) << k;
}

}  // namespace
}  // namespace gimbal
