# Series tests: align vectors (Wahba), rotation splines and slerp series, angular velocity.
# Eigen's JacobiSVD is the independent oracle for align_vectors (the SVD form of the solution);
# the series functions are checked against closed-form motions.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

gimbal_add_test(test_series SOURCES test_align_vectors.cpp test_angular_velocity.cpp test_rotation_spline.cpp
                LIBS Eigen3::Eigen)
