# ceres-solver 2.1 (libceres-dev): rotation.h is header-only templates, but
# it includes glog, which Ceres::ceres brings.
find_package(Ceres REQUIRED)
transforms_atlas_adapter(ceres SOURCES adapter.cc LIBRARIES Ceres::ceres MISTAKES colmajor_r degrees)

add_executable(transforms_atlas_ceres_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_ceres_weakness_test PRIVATE Ceres::ceres GTest::gtest_main)
add_test(NAME atlas_ceres_weaknesses COMMAND transforms_atlas_ceres_weakness_test)
set_tests_properties(atlas_ceres_weaknesses PROPERTIES LABELS atlas)
