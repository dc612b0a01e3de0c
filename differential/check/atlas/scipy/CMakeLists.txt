# scipy 1.10 (python3-scipy) through the batch protocol; TRANSFORMS_SCIPY_PYTHON
# is the project's python3 with scipy and numpy. Mistakes are chosen by the
# environment (TC_MISTAKE=<id>: wxyz_feed, euler_case), not built.
transforms_atlas_protocol_adapter(scipy COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/adapter.py)

add_test(NAME atlas_scipy_weaknesses COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/weakness_test.py)
set_tests_properties(atlas_scipy_weaknesses PROPERTIES LABELS atlas)
