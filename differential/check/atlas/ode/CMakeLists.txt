# ODE 0.16 (libode-dev): pkg-config ode; Debian's build is double
# (ode.pc: precision=dDOUBLE, and ode/precision.h defines dDOUBLE).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
transforms_atlas_adapter(ode SOURCES adapter.cc LIBRARIES PkgConfig::ODE
  MISTAKES unpadded_matrix local_to_dq_from_w)

add_executable(transforms_atlas_ode_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_ode_weakness_test PRIVATE PkgConfig::ODE GTest::gtest_main)
add_test(NAME atlas_ode_weaknesses COMMAND transforms_atlas_ode_weakness_test)
set_tests_properties(atlas_ode_weaknesses PROPERTIES LABELS atlas)
