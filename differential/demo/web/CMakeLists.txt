# The chapter's live figure (issue 14): the toolkit and the demo's scene code
# compiled to one WebAssembly module by emscripten, and the page writer. See
# README.md in this folder.
include(TransformsBrowser)

set(TRANSFORMS_LIVE_MODULE ${CMAKE_CURRENT_BINARY_DIR}/transforms_live_module.js)
set(TRANSFORMS_LIVE_PAGE ${CMAKE_CURRENT_BINARY_DIR}/live.html)

# The page writer is native: it draws the poster with the demo's picture code.
add_executable(transforms_live_page live_page.cc)
target_link_libraries(transforms_live_page PRIVATE transforms_demo_core transforms::svg CLI11::CLI11)
target_compile_definitions(transforms_live_page PRIVATE
  TRANSFORMS_LIVE_MODULE="${TRANSFORMS_LIVE_MODULE}"
  TRANSFORMS_LIVE_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
transforms_set_warnings(transforms_live_page)

if(TRANSFORMS_EMCC)
  # Every library source but the batch kernels (SIMD for the host, not used by
  # the figure), the reference layer (the scene's numbers), the demo's
  # toolkit-only scene code, and the C API.
  get_target_property(reference_dir transforms_reference SOURCE_DIR)
  get_target_property(reference_sources transforms_reference SOURCES)
  list(TRANSFORM reference_sources PREPEND ${reference_dir}/)
  set(reference_include ${reference_dir}/include)
  set(wasm_sources ${TRANSFORMS_LIB_SOURCES} ${reference_sources})
  list(FILTER wasm_sources EXCLUDE REGEX "/batch[^/]*\\.cc$")
  list(APPEND wasm_sources ${PROJECT_SOURCE_DIR}/differential/demo/src/scene_toolkit.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/live_api.cc)
  file(GLOB wasm_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/include/transforms/*.h
       ${PROJECT_SOURCE_DIR}/lib/include/transforms/detail/*.h ${PROJECT_SOURCE_DIR}/lib/src/*.h
       ${reference_include}/transforms_reference/*.h)
  set(exports _live_place _live_reset _live_chapter_code _live_move _live_turn _live_drag_start _live_drag_to
      _live_readout)
  list(JOIN exports "," exports)
  # NODE_PATH: Debian's emcc 3.1.6 finds its acorn module only there.
  # SINGLE_FILE: the .wasm inside the .js, because a page opened from file://
  # cannot fetch a separate .wasm. NDEBUG: the toolkit's Release behaviour.
  add_custom_command(
    OUTPUT ${TRANSFORMS_LIVE_MODULE}
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs
            ${TRANSFORMS_EMCC} -std=c++20 -O2 -DNDEBUG
            -I${PROJECT_SOURCE_DIR}/lib/include -I${reference_include}
            -I${PROJECT_SOURCE_DIR}/differential/demo/src
            -I${CMAKE_CURRENT_SOURCE_DIR} -I${CMAKE_BINARY_DIR}/differential/demo/generated
            ${wasm_sources}
            -sSINGLE_FILE=1 -sMODULARIZE=1 -sEXPORT_NAME=createLiveModule
            -sEXPORTED_FUNCTIONS=${exports} -sEXPORTED_RUNTIME_METHODS=UTF8ToString
            -o ${TRANSFORMS_LIVE_MODULE}
    DEPENDS ${wasm_sources} ${wasm_headers} ${PROJECT_SOURCE_DIR}/differential/demo/src/scene.h
            ${CMAKE_BINARY_DIR}/differential/demo/generated/chapter_bugs.h
            ${CMAKE_CURRENT_SOURCE_DIR}/live_steps.h
    COMMENT "emcc: the toolkit to WebAssembly for the live figure (about 30 s)"
    VERBATIM)
  add_custom_target(transforms_live_module ALL DEPENDS ${TRANSFORMS_LIVE_MODULE})

  # The page the browser tests open (ci/main.sh writes its own copy next to
  # the demo's outputs).
  add_custom_command(
    OUTPUT ${TRANSFORMS_LIVE_PAGE}
    COMMAND transforms_live_page --out ${TRANSFORMS_LIVE_PAGE}
    DEPENDS transforms_live_page ${TRANSFORMS_LIVE_MODULE} ${CMAKE_CURRENT_SOURCE_DIR}/live.html
            ${CMAKE_CURRENT_SOURCE_DIR}/live.js ${CMAKE_CURRENT_SOURCE_DIR}/live_steps.h
    COMMENT "the live figure page"
    VERBATIM)
  add_custom_target(transforms_live_figure ALL DEPENDS ${TRANSFORMS_LIVE_PAGE})
endif()

transforms_add_browser_test(browser_live_figure
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_live_figure.py
  ARGS --page ${TRANSFORMS_LIVE_PAGE} --demo $<TARGET_FILE:transforms_demo>
       --signatures ${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json
       --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots
  NEEDS emcc)

# The same page as a new user meets it (test_live_layout.py), in two tests
# that each fit the browser tests' timeout: the four screens (one a phone,
# touch), then at 1280 x 800 the figure's parts, keys from load, the chapter's
# scene, a narrow window and hostile addresses.
transforms_add_browser_test(browser_live_screens
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_live_layout.py
  ARGS --page ${TRANSFORMS_LIVE_PAGE} --demo $<TARGET_FILE:transforms_demo>
       --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots
       --only 1280x800,1366x768,1920x1080,phone-390x844
  NEEDS emcc)
transforms_add_browser_test(browser_live_input
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_live_layout.py
  ARGS --page ${TRANSFORMS_LIVE_PAGE} --demo $<TARGET_FILE:transforms_demo>
       --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots
       "--only=figure parts,keys,pusher drag,table edge,signs and header,bug labels,chapter scene,narrow window,hostile addresses"
  NEEDS emcc)
