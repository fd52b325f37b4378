# Toolkit tests: small angles, rotation checks, quaternions, axis-angle, kinematics, Eigen interop.
# Eigen is the independent oracle (and the optional gimbal/eigen.hpp is tested here).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

gimbal_add_test(test_toolkit_small_angle SOURCES test_small_angle.cpp)
gimbal_add_test(test_toolkit_kinematics SOURCES test_kinematics.cpp)

# Quaternion <-> matrix round trips: 10^5 random rotations always; 10^6 in a
# separate binary labelled `slow` (skipped by the sanitizer pass: ctest -LE slow).
gimbal_add_test(test_toolkit_roundtrip SOURCES test_roundtrip.cpp)
add_executable(test_toolkit_roundtrip_million test_roundtrip.cpp)
target_compile_definitions(test_toolkit_roundtrip_million PRIVATE GIMBAL_TOOLKIT_ROUNDTRIP_COUNT=1000000)
target_link_libraries(test_toolkit_roundtrip_million PRIVATE gimbal_test_support)
gimbal_set_warnings(test_toolkit_roundtrip_million)
gtest_discover_tests(test_toolkit_roundtrip_million DISCOVERY_TIMEOUT 60 TEST_SUFFIX .million
                     PROPERTIES LABELS "slow;test_toolkit_roundtrip_million")

gimbal_add_test(test_toolkit_matrix_ops SOURCES test_matrix_ops.cpp LIBS Eigen3::Eigen)
gimbal_add_test(test_toolkit_axis_angle_eigen SOURCES test_axis_angle_eigen.cpp LIBS Eigen3::Eigen)
