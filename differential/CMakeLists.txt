find_package(mujoco REQUIRED)

# The adapter: MuJoCo's conventions stated once (header-only).
add_library(transforms_mujoco_adapter INTERFACE)
add_library(transforms::mujoco_adapter ALIAS transforms_mujoco_adapter)
target_include_directories(transforms_mujoco_adapter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/adapter/include)
target_link_libraries(transforms_mujoco_adapter INTERFACE transforms::transforms mujoco::mujoco)

# Suites: filled in by the differential issue.
