# The mutation driver's self-test (the sanity pair of the mutation suite: the
# checker must be able to fail). Runs mutation_driver on fake suites whose
# behaviour is known, and checks that it
#   - counts a documented kill and a documented survivor as matching,
#   - reports a crash as "crashed" and a hang as "hung" (each localized to its
#     test), never as an ordinary kill, and fails the run for them,
#   - stops a run that floods its output with failure messages and counts that
#     test (only) as failed,
#   - judges a suite that is slow as a whole, but whose tests each end in time,
#     by its tests; and fails the run for a crash that no single test repeats,
#   - fails the run for a wrong failing set, a wrong magnitude, a false claim of
#     equivalence and a pattern that names no check,
#   - stops with exit code 2, before any mutant, when the baseline is red;
#   - names the harnesses' case counts it ran with in its results file.
# cmake -DDRIVER=<exe> -DGREEN=<manifest> -DRED=<manifest> -DOUT=<dir> -P check_selftest.cmake
foreach(var DRIVER GREEN RED OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "-D${var}=... is required")
  endif()
endforeach()

function(expect_equal what actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(FATAL_ERROR "self-test: ${what} is '${actual}', expected '${expected}'")
  endif()
  message(STATUS "ok: ${what} = ${expected}")
endfunction()

execute_process(COMMAND ${DRIVER} --manifest ${GREEN} --output-dir ${OUT}/green --time-factor 10
                        --min-time-limit 1 --output-limit-mb 1 --jobs 2
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
expect_equal("exit code with wrong signatures, a crash and a hang" "${result}" "1")
file(READ ${OUT}/green/kill_matrix.json report)
string(JSON schema GET "${report}" schema)
expect_equal("schema" "${schema}" "transforms.kill_matrix/1")
string(JSON passed GET "${report}" passed)
expect_equal("passed" "${passed}" "OFF")
string(JSON count LENGTH "${report}" mutants)
math(EXPR last "${count} - 1")
set(expected_outcome_as-documented killed)
set(expected_ok_as-documented ON)
set(expected_outcome_documented-survivor survived)
set(expected_ok_documented-survivor ON)
set(expected_outcome_crash crashed)
set(expected_ok_crash OFF)
set(expected_outcome_hang hung)
set(expected_ok_hang OFF)
set(expected_outcome_wrong-signature killed)
set(expected_ok_wrong-signature OFF)
set(expected_outcome_wrong-magnitude killed)
set(expected_ok_wrong-magnitude OFF)
set(expected_outcome_false-equivalent killed)
set(expected_ok_false-equivalent OFF)
set(expected_outcome_misspelt-pattern killed)
set(expected_ok_misspelt-pattern OFF)
set(expected_outcome_flood killed)
set(expected_ok_flood ON)
set(expected_outcome_slow killed)
set(expected_ok_slow ON)
set(expected_outcome_interact crashed)
set(expected_ok_interact OFF)
set(seen 0)
foreach(i RANGE ${last})
  string(JSON id GET "${report}" mutants ${i} id)
  string(JSON outcome GET "${report}" mutants ${i} outcome)
  string(JSON ok GET "${report}" mutants ${i} signature_ok)
  expect_equal("${id}: outcome" "${outcome}" "${expected_outcome_${id}}")
  expect_equal("${id}: signature_ok" "${ok}" "${expected_ok_${id}}")
  math(EXPR seen "${seen} + 1")
endforeach()
expect_equal("mutants reported" "${seen}" "11")
# The crash and the hang are pinned on the test that did it.
string(JSON crashed GET "${report}" mutants 2 crashed_checks 0)
expect_equal("crash localized" "${crashed}" "fake/Fake.Beta")
string(JSON hung GET "${report}" mutants 3 hung_checks 0)
expect_equal("hang localized" "${hung}" "fake/Fake.Gamma")
string(JSON flooded GET "${report}" mutants 8 failed_checks 0)
expect_equal("flood pinned on its test" "${flooded}" "fake/Fake.Epsilon")
string(JSON measured GET "${report}" mutants 0 magnitude measured)
expect_equal("magnitude read from the scene" "${measured}" "0.25")
if(NOT EXISTS ${OUT}/green/kill_matrix.md)
  message(FATAL_ERROR "self-test: no kill_matrix.md")
endif()

# (Run with a case count set, as ci/sanitize.sh's pass is: its results file
# must say so, or it would not replay the run.)
execute_process(COMMAND ${CMAKE_COMMAND} -E env TRANSFORMS_PROPERTY_CASES=7
                        ${DRIVER} --manifest ${RED} --output-dir ${OUT}/red --min-time-limit 1
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
expect_equal("exit code with a red baseline" "${result}" "2")
if(NOT output MATCHES "BASELINE NOT GREEN")
  message(FATAL_ERROR "self-test: a red baseline is not announced:\n${output}")
endif()
file(READ ${OUT}/red/kill_matrix.json report)
string(JSON passed GET "${report}" baseline passed)
expect_equal("baseline.passed with a red baseline" "${passed}" "OFF")
string(JSON count LENGTH "${report}" mutants)
expect_equal("mutants run after a red baseline" "${count}" "0")
file(READ ${OUT}/red/kill_matrix.md made)
if(NOT made MATCHES "Made by `TRANSFORMS_PROPERTY_CASES=7 mutation_driver --manifest")
  message(FATAL_ERROR "self-test: the results file does not name the case count it ran with:\n${made}")
endif()
message(STATUS "ok: the results file names the case count")
