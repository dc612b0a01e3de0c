# Bullet 3.24's LinearMath, Debian's default build (btScalar float):
# pkg-config bullet. Its BulletConfig.cmake gives only relative paths, so the
# .pc file is the way in; the adapter needs LinearMath alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_FLOAT REQUIRED IMPORTED_TARGET bullet)
transforms_atlas_adapter(bullet_float SOURCES adapter.cc LIBRARIES PkgConfig::BULLET_FLOAT
  MISTAKES rows_of_4 quat_times_vector)

# The weaknesses are in the code both builds share; ../bullet_double/ tests
# them in double precision, where they are not rounding.
