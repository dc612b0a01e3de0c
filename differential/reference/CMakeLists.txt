# The reference layer (see README.md): the harness's own arithmetic, uniform
# sampler, hard-case families and the chapter's scene, used by properties/, differential/,
# mutants/ and the demo. It uses the toolkit's types and calls none of its
# functions; reference_link_check proves it on the archive.
add_library(transforms_reference STATIC
  src/arithmetic.cc src/hard_cases.cc src/sampling.cc src/scene.cc)
add_library(transforms::reference ALIAS transforms_reference)
target_include_directories(transforms_reference PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/lib/include)
target_compile_features(transforms_reference PUBLIC cxx_std_20)
transforms_set_warnings(transforms_reference)

add_test(NAME reference_link_check
  COMMAND ${CMAKE_COMMAND} -DARCHIVE=$<TARGET_FILE:transforms_reference> -DNM=${CMAKE_NM}
          -DALLOWED=transforms::reference:: -P ${CMAKE_CURRENT_SOURCE_DIR}/link_check.cmake)
set_tests_properties(reference_link_check PROPERTIES LABELS "unit;differential")

# The layer's own checks (label unit): exact answers for the yardsticks.
transforms_add_unit_test(reference_test test/reference_test.cc LINK transforms::reference NO_MUTANTS)
