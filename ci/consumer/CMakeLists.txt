# A project outside the tree that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.25)
project(transforms_consumer LANGUAGES CXX)
find_package(transforms 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE transforms::transforms)

# transforms_check on the installed toolkit through the C ABI shim the package
# ships as an example, registered the way a user registers their own library.
if(TARGET transforms::check)
  enable_testing()
  add_library(consumer_abi SHARED ${TRANSFORMS_CHECK_DIR}/toolkit_shim.cc)
  target_link_libraries(consumer_abi PRIVATE transforms::transforms)
  transforms_add_check(consumer_check TARGET consumer_abi)

  # A user's own glue starts as a copy of an atlas adapter (installed under
  # share/transforms/check/atlas/): MuJoCo's here, built as the user would,
  # must pass; the same glue with one of its listed mistakes compiled in must
  # be told, by the convention it breaks.
  find_package(mujoco REQUIRED)
  foreach(glue IN ITEMS consumer_glue consumer_glue_mistake)
    add_library(${glue} SHARED ${TRANSFORMS_CHECK_DIR}/atlas/mujoco/adapter.cc)
    target_link_libraries(${glue} PRIVATE mujoco::mujoco transforms::transforms)
  endforeach()
  target_compile_definitions(consumer_glue_mistake PRIVATE TC_MISTAKE_deriv_world)
  transforms_add_check(consumer_glue_check TARGET consumer_glue)
  transforms_add_check(consumer_glue_mistake_check TARGET consumer_glue_mistake)
  set_tests_properties(consumer_glue_mistake_check PROPERTIES
    PASS_REGULAR_EXPRESSION "in deriv_quat only: angular velocities in the world frame")
endif()
