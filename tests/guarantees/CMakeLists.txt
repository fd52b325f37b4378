# The tests behind docs/guarantees.md: what every C++ entry point does with bad or extreme
# input, the API's noexcept contract, and the accuracy figures the doc quotes.
# The batch rows (test_batch.cpp) only where the batch engine is built.
set(_sources test_nonfinite.cpp test_extreme.cpp test_nonrotation.cpp test_api.cpp
             test_accuracy.cpp)
if(TARGET gimbal::batch)
  gimbal_add_test(test_guarantees SOURCES ${_sources} test_batch.cpp LIBS gimbal::batch)
  target_compile_definitions(test_guarantees PRIVATE GIMBAL_TEST_BATCH=1)
else()
  gimbal_add_test(test_guarantees SOURCES ${_sources})
  target_compile_definitions(test_guarantees PRIVATE GIMBAL_TEST_BATCH=0)
endif()
