gimbal_add_test(test_batch SOURCES test_batch.cpp test_batch_targets.cpp LIBS gimbal::batch)
