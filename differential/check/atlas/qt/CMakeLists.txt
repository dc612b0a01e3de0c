# Qt 5 QtGui (qtbase5-dev): QQuaternion, QMatrix3x3, QMatrix4x4, all float.
find_package(Qt5 REQUIRED COMPONENTS Gui)
transforms_atlas_adapter(qt SOURCES adapter.cc LIBRARIES Qt5::Gui MISTAKES vector4d_order data_layout)

add_executable(transforms_atlas_qt_weakness_test weakness_test.cc)
target_link_libraries(transforms_atlas_qt_weakness_test PRIVATE Qt5::Gui GTest::gtest_main)
add_test(NAME atlas_qt_weaknesses COMMAND transforms_atlas_qt_weakness_test)
set_tests_properties(atlas_qt_weaknesses PROPERTIES LABELS atlas)
