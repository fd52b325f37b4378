gimbal_add_test(test_core SOURCES test_convention.cpp test_units.cpp test_quaternion_convention.cpp
                 test_flat_arrays.cpp)
