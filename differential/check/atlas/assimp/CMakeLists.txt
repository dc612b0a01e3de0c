# assimp 5.2 (libassimp-dev): its CMake package gives assimp::assimp. The
# adapter uses only the math headers' double templates.
find_package(assimp CONFIG REQUIRED)
transforms_atlas_adapter(assimp SOURCES adapter.cc LIBRARIES assimp::assimp MISTAKES euler_ctor transpose_inverse)

add_executable(transforms_atlas_assimp_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_assimp_weakness_test PRIVATE assimp::assimp GTest::gtest_main)
add_test(NAME atlas_assimp_weaknesses COMMAND transforms_atlas_assimp_weakness_test)
set_tests_properties(atlas_assimp_weaknesses PROPERTIES LABELS atlas)
