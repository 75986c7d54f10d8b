# Connectors and partial bases per domain. An OBJECT library so every
# registration in it is linked, referenced or not. Sources are globbed.
file(GLOB_RECURSE domain_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(causeway_domains OBJECT ${domain_sources})
target_include_directories(causeway_domains PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(causeway_domains PRIVATE ${CAUSEWAY_WARNINGS})
target_link_libraries(causeway_domains PUBLIC causeway_model)
