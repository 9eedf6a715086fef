# Where a test lives:
#   tests/libshared/, tests/formats/   unit tests of those folders, a file per module
#   tests/STAGE/                       unit tests of tools/gv-STAGE's library (tests/remesh/ for gv-remesh)
#   tests/gv-NAME/CASE/                golden cases of tools/gv-NAME (cmd, ref/), registered by gv_add_tool
#   tests/testgen/                     gv-testgen, which makes the golden cases' inputs, a file per kind
#   tests/character/, reconstruction/  across stages, on synthetic and real captures
#   tests/golden/                      the golden runner and its tolerances
# Benchmark programs live in bench/, run by scripts/bench*.
add_subdirectory(testgen)
file(GLOB gv_unit_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${gv_unit_dirs})
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(n ${d} NAME)
  if(NOT n STREQUAL "testgen")
    add_subdirectory(${d})
  endif()
endforeach()
