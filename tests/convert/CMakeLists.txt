# Conversions. Euler angles <-> matrix: forward, inverse, near-singular set, peers, continuity,
# seed errata, and the measurement behind docs/conventions.md's choice of inverse method.
# Eigen is the independent implementation the tests compare against (never used by gimbal).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

set(_gimbal_euler_data_dir "${PROJECT_SOURCE_DIR}/tests/data")

gimbal_add_test(test_euler
  SOURCES test_euler_forward.cpp test_euler_inverse.cpp test_euler_near_singular.cpp
          test_euler_peers.cpp test_euler_continuity.cpp test_euler_series.cpp
          test_seed_errata.cpp
          test_inverse_methods.cpp
  LIBS Eigen3::Eigen)
target_compile_definitions(test_euler PRIVATE GIMBAL_TEST_DATA_DIR="${_gimbal_euler_data_dir}")

# The full accuracy check: 10^6 uniform rotations x 24 conventions, double and float. Labeled
# `slow` (the sanitizer pass runs `ctest -LE slow`); test_euler always runs a 2*10^4 variant.
# Registered with add_test, not gimbal_add_test, so that it carries the `slow` label.
add_executable(test_euler_slow test_euler_slow.cpp)
target_link_libraries(test_euler_slow PRIVATE gimbal_test_support Eigen3::Eigen)
gimbal_set_warnings(test_euler_slow)
add_test(NAME test_euler_slow COMMAND test_euler_slow)
set_tests_properties(test_euler_slow PROPERTIES LABELS "slow;test_euler_slow" TIMEOUT 300)

# Quaternion <-> matrix round trips: 10^5 random rotations always; 10^6 in a separate binary
# labelled `slow` (skipped by the sanitizer pass: ctest -LE slow).
gimbal_add_test(test_quaternion_roundtrip SOURCES test_quaternion_roundtrip.cpp)
add_executable(test_quaternion_roundtrip_million test_quaternion_roundtrip.cpp)
target_compile_definitions(test_quaternion_roundtrip_million
                           PRIVATE GIMBAL_QUATERNION_ROUNDTRIP_COUNT=1000000)
target_link_libraries(test_quaternion_roundtrip_million PRIVATE gimbal_test_support)
gimbal_set_warnings(test_quaternion_roundtrip_million)
gtest_discover_tests(test_quaternion_roundtrip_million DISCOVERY_TIMEOUT 60 TEST_SUFFIX .million
                     PROPERTIES LABELS "slow;test_quaternion_roundtrip_million")

# Axis-angle and rotation vectors against Eigen's AngleAxis, and the gimbal/eigen.hpp conversions.
gimbal_add_test(test_axis_angle_eigen SOURCES test_axis_angle_eigen.cpp LIBS Eigen3::Eigen)

# Poses: Eigen's Isometry3d and Matrix4 storage as the independent implementation.
gimbal_add_test(test_pose SOURCES test_pose.cpp LIBS Eigen3::Eigen)

# Change of frame conventions (convert/frame_change.hpp): basis changes, the published maps of
# Unity's ROS-TCP-Connector, mavros, OpenCV/OpenGL and Blender's glTF exporter, ecosystem presets.
gimbal_add_test(test_frame_change SOURCES test_frame_change.cpp)
