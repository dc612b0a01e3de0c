find_package(mujoco REQUIRED)

# The adapter: MuJoCo's conventions stated once (header-only).
add_library(transforms_mujoco_adapter INTERFACE)
add_library(transforms::mujoco_adapter ALIAS transforms_mujoco_adapter)
# It does not link the toolkit itself: each test links the toolkit target it
# checks (the real one, or a mutant from mutants/), and only the headers are shared.
target_include_directories(transforms_mujoco_adapter INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/adapter/include ${PROJECT_SOURCE_DIR}/lib/include)
target_link_libraries(transforms_mujoco_adapter INTERFACE mujoco::mujoco)

# Suites: filled in by the differential issue.

add_subdirectory(demo)
