# glm 0.9.9 (libglm-dev, header-only): its CMake package gives glm::glm.
find_package(glm REQUIRED)
transforms_atlas_adapter(glm SOURCES adapter.cc LIBRARIES glm::glm MISTAKES make_quat column_major)

add_executable(transforms_atlas_glm_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_glm_weakness_test PRIVATE glm::glm GTest::gtest_main)
add_test(NAME atlas_glm_weaknesses COMMAND transforms_atlas_glm_weakness_test)
set_tests_properties(atlas_glm_weaknesses PROPERTIES LABELS atlas)
