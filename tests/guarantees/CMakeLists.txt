# The tests behind docs/guarantees.md: what every C++ entry point does with bad or extreme
# input, the API's noexcept/[[nodiscard]] contract, and the accuracy figures the doc quotes.
gimbal_add_test(test_guarantees
  SOURCES test_nonfinite.cpp test_extreme.cpp test_nonrotation.cpp test_api.cpp
          test_accuracy.cpp test_batch.cpp
  LIBS gimbal::batch)
target_compile_definitions(test_guarantees PRIVATE
  GIMBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
