cmake_minimum_required(VERSION 3.25)
project(transforms VERSION 0.1.0 DESCRIPTION "Rigid transforms, proven against MuJoCo" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRANSFORMS_BUILD_HARNESS "Build the properties, differential, mutant, demo and bench suites" ON)
option(TRANSFORMS_BUILD_MUTANTS "Build the mutant library variants and the mutation suite (needs the harness)" ON)
option(TRANSFORMS_NATIVE "Generate code for this machine (-march=native); for benchmarking only" OFF)
set(TRANSFORMS_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")
option(TRANSFORMS_FUZZ "Build the libFuzzer targets (clang only; ci/fuzz.sh builds and runs them)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TransformsWarnings)

if(TRANSFORMS_SANITIZE)
  add_compile_options(-fsanitize=${TRANSFORMS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TRANSFORMS_SANITIZE})
endif()
if(TRANSFORMS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRANSFORMS_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 (see ci/fuzz.sh)")
  endif()
  # Coverage feedback from everything the targets reach (the library, the
  # demo's option parsing); each target links libFuzzer's main itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TRANSFORMS_NATIVE)
  add_compile_options(-march=native)
endif()

if(TRANSFORMS_BUILD_HARNESS)
  enable_testing()
  # Every package the harness uses, found once, here: their imported targets
  # are then visible in every folder below (the mutants' relinks included).
  # ci/install-deps.sh installs them all (Debian 12 packages).
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  find_package(mujoco REQUIRED)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(glog REQUIRED)  # included by ceres/rotation.h (the ceres oracle, header-only)
  find_package(benchmark REQUIRED)
  find_package(glm REQUIRED)  # header-only (libglm-dev): the bench's peer twins, the atlas
  find_package(Threads REQUIRED)
  include(TransformsTesting)
endif()

add_subdirectory(lib)

if(TRANSFORMS_BUILD_HARNESS)
  add_subdirectory(properties)
  add_subdirectory(differential)
  if(TRANSFORMS_BUILD_MUTANTS)
    add_subdirectory(mutants)
  endif()
  add_subdirectory(bench)
  add_subdirectory(ci)
endif()
