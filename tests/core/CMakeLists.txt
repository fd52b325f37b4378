gimbal_add_test(test_core SOURCES test_smoke.cpp)
