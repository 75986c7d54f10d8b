# The engine, one library per stage; data flows one way:
# netlist → flatten → structure → compile → solve.
foreach(stage common symbolic model netlist instantiate flatten events simplify structure analysis compile solve pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
