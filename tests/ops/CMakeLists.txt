# The operations on rotations (include/gimbal/ops/): small angles, kinematics, matrix
# operations, identify, and the series functions (align vectors, rotation splines and slerp
# series, angular velocity). Eigen is the independent oracle (JacobiSVD for nearest_rotation
# and align_vectors, its own conversions to build identify's samples); the series functions are
# also checked against closed-form motions.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

gimbal_add_test(test_ops_small_angle SOURCES test_small_angle.cpp)
gimbal_add_test(test_ops_kinematics SOURCES test_kinematics.cpp)
gimbal_add_test(test_ops_matrix_ops SOURCES test_matrix_ops.cpp LIBS Eigen3::Eigen)
gimbal_add_test(test_identify SOURCES test_identify.cpp LIBS Eigen3::Eigen)
gimbal_add_test(test_series SOURCES test_align_vectors.cpp test_angular_velocity.cpp
                test_rotation_spline.cpp LIBS Eigen3::Eigen)

# SO(3) and SE(3) Lie calculus: MPFR for the coefficient functions, Eigen's MatrixFunctions
# (exp, log of the 4x4 hat) in long double, finite differences in long double.
find_path(GIMBAL_MPFR_INCLUDE_DIR mpfr.h)
find_library(GIMBAL_MPFR_LIBRARY NAMES mpfr)
gimbal_add_test(test_ops_lie SOURCES test_lie.cpp LIBS Eigen3::Eigen ${GIMBAL_MPFR_LIBRARY})
target_include_directories(test_ops_lie PRIVATE ${GIMBAL_MPFR_INCLUDE_DIR})

# identify_frames (ops/identify_frames.hpp): hidden frame changes made with Eigen.
gimbal_add_test(test_identify_frames SOURCES test_identify_frames.cpp LIBS Eigen3::Eigen)
