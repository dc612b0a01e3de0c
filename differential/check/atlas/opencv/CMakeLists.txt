# OpenCV 4.6's core module (libopencv-core-dev). That package ships neither
# OpenCVConfig.cmake nor opencv4.pc (both are in libopencv-dev, with every
# other module): the header and the library are found directly.
find_path(TRANSFORMS_ATLAS_OPENCV_INCLUDE_DIR opencv2/core/quaternion.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(TRANSFORMS_ATLAS_OPENCV_CORE opencv_core REQUIRED)
transforms_atlas_adapter(opencv SOURCES adapter.cc LIBRARIES ${TRANSFORMS_ATLAS_OPENCV_CORE}
  INCLUDES ${TRANSFORMS_ATLAS_OPENCV_INCLUDE_DIR} MISTAKES concatenate long_way)

add_executable(transforms_atlas_opencv_weakness_test weakness_test.cc)
target_include_directories(transforms_atlas_opencv_weakness_test PRIVATE ${TRANSFORMS_ATLAS_OPENCV_INCLUDE_DIR})
target_link_libraries(transforms_atlas_opencv_weakness_test PRIVATE ${TRANSFORMS_ATLAS_OPENCV_CORE} GTest::gtest_main)
add_test(NAME atlas_opencv_weaknesses COMMAND transforms_atlas_opencv_weakness_test)
set_tests_properties(atlas_opencv_weaknesses PROPERTIES LABELS atlas)
