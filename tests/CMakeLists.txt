# Unit tests mirror the source tree: tests/libshared/, tests/formats/. Golden cases live in
# tests/gv-NAME/ and are registered by gv_add_tool.
add_subdirectory(testgen)
file(GLOB gv_unit_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${gv_unit_dirs})
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(n ${d} NAME)
  if(NOT n STREQUAL "testgen")
    add_subdirectory(${d})
  endif()
endforeach()
