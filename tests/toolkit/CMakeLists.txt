# Toolkit tests: small angles, rotation checks, quaternions, axis-angle, kinematics, Eigen interop.
# Eigen is the independent oracle (and the optional gimbal/eigen.hpp is tested here).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

gimbal_add_test(test_toolkit_small_angle SOURCES test_small_angle.cpp)
gimbal_add_test(test_toolkit_kinematics SOURCES test_kinematics.cpp)
