# Bullet 3.24's LinearMath, Debian's default build (btScalar float):
# pkg-config bullet. Its BulletConfig.cmake gives only relative paths, so the
# .pc file is the way in; the adapter needs LinearMath alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_FLOAT REQUIRED IMPORTED_TARGET bullet)
transforms_atlas_adapter(bullet_float SOURCES adapter.cc LIBRARIES PkgConfig::BULLET_FLOAT
  MISTAKES rows_of_4 quat_times_vector)

# The weaknesses are in the code both builds share; ../bullet_double/ tests
# them in double precision, where they are not rounding. This test shows the
# ones that float makes far larger than its rounding.
add_executable(transforms_atlas_bullet_float_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_bullet_float_weakness_test PRIVATE PkgConfig::BULLET_FLOAT GTest::gtest_main)
add_test(NAME atlas_bullet_float_weaknesses COMMAND transforms_atlas_bullet_float_weakness_test)
set_tests_properties(atlas_bullet_float_weaknesses PROPERTIES LABELS atlas)
