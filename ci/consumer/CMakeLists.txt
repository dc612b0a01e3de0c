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
endif()
