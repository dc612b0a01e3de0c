# MRPT 2.5 mrpt-math (libmrpt-math-dev): its CMake package gives mrpt::math.
find_package(mrpt-math REQUIRED)
transforms_atlas_adapter(mrpt SOURCES adapter.cc LIBRARIES mrpt::math MISTAKES cross_order rpy_order)

add_executable(transforms_atlas_mrpt_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_mrpt_weakness_test PRIVATE mrpt::math GTest::gtest_main)
add_test(NAME atlas_mrpt_weaknesses COMMAND transforms_atlas_mrpt_weakness_test)
set_tests_properties(atlas_mrpt_weaknesses PROPERTIES LABELS atlas)
