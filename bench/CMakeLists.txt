# Benchmarks, built with -DCAUSEWAY_BENCH=ON and run on demand by the scripts
# in this folder (bench/README.md); never part of the test suite.
#
# The baselines need only SUNDIALS and KLU, so this folder also configures on
# its own (cmake -S bench -B ...) while the engine is mid-edit.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(causeway_bench LANGUAGES C CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/dependencies.cmake)
endif()

add_executable(handwritten_ida rc_ladder/handwritten_ida.c)
target_link_libraries(handwritten_ida PRIVATE causeway_sundials)
target_compile_options(handwritten_ida PRIVATE -Wall -Wextra)
set_target_properties(handwritten_ida PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
