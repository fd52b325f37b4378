gimbal_add_test(test_core SOURCES test_convention.cpp test_units.cpp test_quaternion_convention.cpp
                 test_flat_arrays.cpp test_rotation_types.cpp)
# Its own binary: it turns GIMBAL_ASSERT on for every inline function it instantiates.
gimbal_add_test(test_assert SOURCES test_assert.cpp)
# Frame conventions (core/frame.hpp): presets, parsing, refusals.
gimbal_add_test(test_frame SOURCES test_frame.cpp)
