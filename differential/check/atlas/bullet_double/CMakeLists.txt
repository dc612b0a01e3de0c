# Bullet 3.24's LinearMath, Debian's double build (libLinearMath-float64):
# pkg-config bullet-float64, whose flags carry -DBT_USE_DOUBLE_PRECISION.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_DOUBLE REQUIRED IMPORTED_TARGET bullet-float64)
transforms_atlas_adapter(bullet_double SOURCES adapter.cc LIBRARIES PkgConfig::BULLET_DOUBLE
  MISTAKES rows_of_4 quat_times_vector)

add_executable(transforms_atlas_bullet_double_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_bullet_double_weakness_test PRIVATE PkgConfig::BULLET_DOUBLE GTest::gtest_main)
add_test(NAME atlas_bullet_double_weaknesses COMMAND transforms_atlas_bullet_double_weakness_test)
set_tests_properties(atlas_bullet_double_weaknesses PROPERTIES LABELS atlas)
