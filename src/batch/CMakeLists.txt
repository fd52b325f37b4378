# gimbal::batch: the compiled batch engine.
add_library(gimbal_batch STATIC batch_scalar.cpp)
add_library(gimbal::batch ALIAS gimbal_batch)
target_link_libraries(gimbal_batch PUBLIC gimbal::gimbal)
set_target_properties(gimbal_batch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME batch)
gimbal_set_warnings(gimbal_batch)
set(GIMBAL_EXPORT_TARGETS ${GIMBAL_EXPORT_TARGETS} gimbal_batch PARENT_SCOPE)
