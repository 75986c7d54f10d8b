# The component library, one folder per package of NETLIST.md section 2. An
# OBJECT library so every registration in it is linked, referenced or not.
# Sources are globbed: adding a component is adding its file pair.
file(GLOB_RECURSE component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(causeway_components OBJECT ${component_sources})
target_include_directories(causeway_components PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(causeway_components PRIVATE ${CAUSEWAY_WARNINGS})
target_link_libraries(causeway_components PUBLIC causeway_domains causeway_model)
