# identify(): which convention produced these numbers. Eigen builds the samples independently.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
gimbal_add_test(test_identify SOURCES test_identify.cpp LIBS Eigen3::Eigen)
