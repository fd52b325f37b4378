#pragma once
// Pose <-> 4x4 homogeneous matrix [R t; 0 0 0 1], row- or column-major, and its input check.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// How sixteen numbers hold a 4x4 matrix. row_major: entry (i, j) at 4 i + j (NumPy, SciPy's
/// RigidTransform.as_matrix, ROS's tf2 printed rows, the CLI's matrix4); column_major: at
/// 4 j + i (Eigen's default storage, OpenGL, three.js's Matrix4.elements, glTF).
enum class MatrixLayout : std::uint8_t { row_major, column_major };

namespace detail {
[[nodiscard]] constexpr std::size_t index4(MatrixLayout layout, int i, int j) noexcept {
  return static_cast<std::size_t>(layout == MatrixLayout::row_major ? 4 * i + j : 4 * j + i);
}
}  // namespace detail

/// The sixteen entries of [R t; 0 0 0 1] in `layout`.
template <class T>
[[nodiscard]] constexpr std::array<T, 16> to_matrix4(const Pose<T>& pose,
                                                     MatrixLayout layout) noexcept {
  std::array<T, 16> a{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[detail::index4(layout, i, j)] = pose.rotation()(i, j);
    a[detail::index4(layout, i, 3)] = pose.translation()[i];
  }
  a[detail::index4(layout, 3, 3)] = T(1);
  return a;
}

/// Reads the pose of sixteen numbers p[0..16) in `layout` (any alignment): the rotation block
/// and the last column. The bottom row is not read: check it first with check_matrix4.
template <class T>
[[nodiscard]] constexpr Pose<T> from_matrix4(const T* p, MatrixLayout layout) noexcept {
  Mat3<T> R;
  Vec3<T> t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = p[detail::index4(layout, i, j)];
    t[i] = p[detail::index4(layout, i, 3)];
  }
  return Pose<T>(R, t);
}

enum class Matrix4Defect : std::uint8_t {
  none,        ///< a rigid transform within tolerance
  non_finite,  ///< an entry is NaN or infinite (entry_row, entry_col say which)
  bottom_row,  ///< the bottom row is not 0 0 0 1 (entry_row = 3, entry_col the worst entry)
  rotation,    ///< the rotation block is not a rotation (rotation says why)
};

/// What check_matrix4 found. Converts to true only for a rigid transform; `reason()` says why
/// not, and the entry fields say where (0-based row and column of the 4x4 matrix).
template <class T>
struct Matrix4Check {
  Matrix4Defect defect = Matrix4Defect::none;
  int entry_row = -1;
  int entry_col = -1;
  T bottom_row_error = 0;     ///< max |bottom row - (0 0 0 1)|
  RotationCheck<T> rotation;  ///< the rotation block's check (is_rotation)

  [[nodiscard]] explicit constexpr operator bool() const noexcept {
    return defect == Matrix4Defect::none;
  }
  [[nodiscard]] constexpr const char* reason() const noexcept {
    switch (defect) {
      case Matrix4Defect::none:
        return "a rigid transform";
      case Matrix4Defect::non_finite:
        return "has a NaN or infinite entry";
      case Matrix4Defect::bottom_row:
        return "bottom row is not 0 0 0 1 (a projective matrix, or a transposed layout)";
      default:
        return rotation.reason();
    }
  }
};

/// Checks sixteen numbers in `layout` as a rigid transform, in this order: every entry finite;
/// the bottom row 0 0 0 1 within `tol` entry-wise; the rotation block a rotation under the
/// input-tolerance policy of docs/guarantees.md (is_rotation with `tol`).
template <class T>
[[nodiscard]] inline Matrix4Check<T> check_matrix4(const T* p, MatrixLayout layout,
                                                   T tol = kInputTolerance<T>) noexcept {
  Matrix4Check<T> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(p[detail::index4(layout, i, j)])) {
        out.defect = Matrix4Defect::non_finite;
        out.entry_row = i;
        out.entry_col = j;
        return out;
      }
  for (int j = 0; j < 4; ++j) {
    const T e = std::abs(p[detail::index4(layout, 3, j)] - (j == 3 ? T(1) : T(0)));
    if (e > out.bottom_row_error) {
      out.bottom_row_error = e;
      out.entry_col = j;
    }
  }
  if (out.bottom_row_error > tol) {
    out.defect = Matrix4Defect::bottom_row;
    out.entry_row = 3;
    return out;
  }
  out.entry_col = -1;
  out.rotation = is_rotation(from_matrix4(p, layout).rotation(), tol);
  if (!out.rotation) out.defect = Matrix4Defect::rotation;
  return out;
}

}  // namespace gimbal
