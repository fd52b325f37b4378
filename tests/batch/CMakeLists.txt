# The batch engine against the scalar reference on every dispatch target (needs gimbal::batch).
if(TARGET gimbal::batch)
  gimbal_add_test(test_batch SOURCES test_batch.cpp test_batch_targets.cpp LIBS gimbal::batch)
endif()
