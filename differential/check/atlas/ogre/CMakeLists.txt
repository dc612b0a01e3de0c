# OGRE 1.12 (libogre-1.12-dev): its CMake package gives the imported target
# OgreMain, which carries the include directory /usr/include/OGRE.
find_package(OGRE 1.12 CONFIG REQUIRED)
transforms_atlas_adapter(ogre SOURCES adapter.cc LIBRARIES OgreMain MISTAKES rotation_to_reversed degree_angle)

add_executable(transforms_atlas_ogre_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_ogre_weakness_test PRIVATE OgreMain GTest::gtest_main)
add_test(NAME atlas_ogre_weaknesses COMMAND transforms_atlas_ogre_weakness_test)
set_tests_properties(atlas_ogre_weaknesses PROPERTIES LABELS atlas)
