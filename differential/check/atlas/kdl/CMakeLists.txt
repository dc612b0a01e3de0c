# Orocos KDL 1.5 (liborocos-kdl-dev): its CMake config gives variables, not
# an imported target (orocos_kdl_LIBRARIES is the library's name).
find_package(orocos_kdl REQUIRED)
transforms_atlas_adapter(kdl SOURCES adapter.cc LIBRARIES ${orocos_kdl_LIBRARIES}
  INCLUDES ${orocos_kdl_INCLUDE_DIRS} MISTAKES w_first rows_as_columns)

add_executable(transforms_atlas_kdl_weakness_test weakness_test.cc)
target_include_directories(transforms_atlas_kdl_weakness_test PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(transforms_atlas_kdl_weakness_test PRIVATE ${orocos_kdl_LIBRARIES} GTest::gtest_main)
add_test(NAME atlas_kdl_weaknesses COMMAND transforms_atlas_kdl_weakness_test)
set_tests_properties(atlas_kdl_weaknesses PROPERTIES LABELS atlas)
