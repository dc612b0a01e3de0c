# ROS tf2 0.7 (libtf2-dev): pkg-config tf2 (its catkin CMake config pulls in
# the ROS message packages as well; LinearMath is header code plus libtf2).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TF2 REQUIRED IMPORTED_TARGET tf2)
transforms_atlas_adapter(tf2 SOURCES adapter.cc LIBRARIES PkgConfig::TF2 MISTAKES xyzw_ctor set_euler)

add_executable(transforms_atlas_tf2_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_tf2_weakness_test PRIVATE PkgConfig::TF2 GTest::gtest_main)
add_test(NAME atlas_tf2_weaknesses COMMAND transforms_atlas_tf2_weakness_test)
set_tests_properties(atlas_tf2_weaknesses PROPERTIES LABELS atlas)
