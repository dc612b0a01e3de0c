# Eigen 3.4 (libeigen3-dev, header-only): its CMake package gives Eigen3::Eigen.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
transforms_atlas_adapter(eigen SOURCES adapter.cc LIBRARIES Eigen3::Eigen MISTAKES coeffs_order colmajor_map)

add_executable(transforms_atlas_eigen_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_eigen_weakness_test PRIVATE Eigen3::Eigen GTest::gtest_main)
add_test(NAME atlas_eigen_weaknesses COMMAND transforms_atlas_eigen_weakness_test)
set_tests_properties(atlas_eigen_weaknesses PROPERTIES LABELS atlas)
