# The corpus that grades transforms_check (README.md): two correct bases, each
# turned by TC_CORPUS_VARIANT into any variant of variants.json, and the test
# that runs the checker on every variant and writes the confusion table.

# transforms_check_add_corpus_base(<target> <source>): a base as a shared
# library exporting every function of abi.h.
function(transforms_check_add_corpus_base target source)
  add_library(${target} SHARED ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/differential/check/include)
  target_compile_features(${target} PRIVATE cxx_std_20)
  transforms_set_warnings(${target})
endfunction()
transforms_check_add_corpus_base(transforms_check_corpus_plain plain_base.cc)
transforms_check_add_corpus_base(transforms_check_corpus_eigen eigen_base.cc)
target_link_libraries(transforms_check_corpus_eigen PRIVATE Eigen3::Eigen)

# Each base, with no variant, against the other and against our toolkit
# through the ABI, and every variant against what it claims to compute.
add_executable(transforms_check_corpus_self_test self_test.cc)
target_link_libraries(transforms_check_corpus_self_test PRIVATE ${CMAKE_DL_LIBS})
target_compile_features(transforms_check_corpus_self_test PRIVATE cxx_std_20)
transforms_set_warnings(transforms_check_corpus_self_test)
add_test(NAME check_corpus_self_test
  COMMAND transforms_check_corpus_self_test $<TARGET_FILE:transforms_check_corpus_plain>
    $<TARGET_FILE:transforms_check_corpus_eigen> $<TARGET_FILE:transforms_check_toolkit>)
set_tests_properties(check_corpus_self_test PROPERTIES LABELS check TIMEOUT 120)

# The grade: transforms_check on every variant (~330 runs, two at a time).
add_test(NAME check_corpus
  COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.py
    --checker $<TARGET_FILE:transforms_check>
    --plain $<TARGET_FILE:transforms_check_corpus_plain>
    --eigen $<TARGET_FILE:transforms_check_corpus_eigen>
    --out ${CMAKE_CURRENT_BINARY_DIR}/corpus.md)
set_tests_properties(check_corpus PROPERTIES LABELS check TIMEOUT 600)
