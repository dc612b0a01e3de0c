# Generated properties (label: property), one test binary per unit under test.
# Each binary replays regressions/<unit>.txt before its generated cases; see
# README.md for the list of laws, their tolerances and what they cannot catch.
#
# The generators (one file per generated type) and the harness (laws, the
# regression codec) are header-only and reached by relative includes; they
# build on the reference layer (differential/reference). The helper links the
# toolkit, so the mutation suite relinks these same objects against each
# mutant toolkit.
# Each property (each gtest case) is its own CTest test, labelled property and
# named <binary>/<Unit>.<Law>, discovered from the binary when ctest runs
# (PRE_TEST: the build never runs a test binary). The whole-binary test that
# the helper registers is kept, disabled, because the mutation suite reads the
# binary and its settings from it; so nothing runs twice.
# Every binary links the reference layer (our own arithmetic, sampler, hard
# cases and scene).
function(properties_add suite source)
  transforms_add_property_test(${suite} ${source})
  target_link_libraries(${suite} PRIVATE transforms::reference)
  gtest_discover_tests(${suite} TEST_PREFIX "${suite}/" DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS property TIMEOUT 120)
  set_tests_properties(${suite} PROPERTIES DISABLED TRUE)
endfunction()

foreach(unit IN ITEMS quaternion vector rotation lie kinematics frame euler nearest_rotation se3 average)
  properties_add(properties_${unit} ${unit}_properties.cc)
endforeach()

# The generators' own checks: what they draw, how they shrink, how they print.
properties_add(properties_generators generators_test.cc)
