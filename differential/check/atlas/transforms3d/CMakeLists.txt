# transforms3d 0.4 (python3-transforms3d) through the batch protocol, run by
# the project's python3 (TRANSFORMS_SCIPY_PYTHON: it needs numpy too).
# Mistakes are chosen by the environment (TC_MISTAKE=<id>: qmult_order,
# long_way), not built.
transforms_atlas_protocol_adapter(transforms3d COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/adapter.py)

add_test(NAME atlas_transforms3d_weaknesses COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/weakness_test.py)
set_tests_properties(atlas_transforms3d_weaknesses PROPERTIES LABELS atlas)
