# ignition-math 6 (libignition-math-dev): its CMake package gives
# ignition-math6::ignition-math6 (the statics UnitZ, Identity live in the
# shared library).
find_package(ignition-math6 REQUIRED)
transforms_atlas_adapter(ignition SOURCES adapter.cc LIBRARIES ignition-math6::ignition-math6
  MISTAKES ros_order pose_plus)

add_executable(transforms_atlas_ignition_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_ignition_weakness_test PRIVATE ignition-math6::ignition-math6
  GTest::gtest_main)
add_test(NAME atlas_ignition_weaknesses COMMAND transforms_atlas_ignition_weakness_test)
set_tests_properties(atlas_ignition_weaknesses PROPERTIES LABELS atlas)
