# MuJoCo 2.2 itself (libmujoco-dev): the checker's own twins through the ABI,
# the atlas's noise floor. No weakness test: the checker compares with these
# very functions.
find_package(mujoco REQUIRED)
transforms_atlas_adapter(mujoco SOURCES adapter.cc LIBRARIES mujoco::mujoco MISTAKES deriv_world mulmatvec)
