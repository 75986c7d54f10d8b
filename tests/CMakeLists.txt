find_package(GTest REQUIRED)
include(GoogleTest)
# tests/ mirrors the source tree; each folder with a CMakeLists.txt is a test suite.
file(GLOB_RECURSE test_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
foreach(list ${test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
