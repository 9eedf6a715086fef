# One fuzz target per reader of outside data (tests/fuzz/NAME.cpp), its seeds in seeds/NAME/ and the
# inputs that once crashed it in regressions/NAME/. With GV_FUZZ (scripts/fuzz, clang) each is a libFuzzer
# binary; otherwise it is linked with replay.cpp and ctest runs its seeds and regressions (fuzz/NAME).
add_library(gv_fuzz STATIC fuzz.cpp)
target_compile_options(gv_fuzz PRIVATE ${GV_WARNINGS})
target_link_libraries(gv_fuzz PUBLIC gv_shared)

set(gv_fuzz_targets
  "rig: gv_format_rig"
  "middlebury: gv_format_calibration"
  "tsinghua: gv_format_calibration"
  "mit: gv_format_calibration"
  "capture: gv_format_capture"
  "ply: gv_format_mesh"
  "obj: gv_format_mesh"
  "off: gv_format_mesh"
  "vdb: gv_format_volume"
  "exr: gv_format_geometry_image"
  "avi: gv_format_geometry_video"
  "png: gv_format_png"
  "motion_graph: gv_format_motion_graph")
set(gv_fuzz_names "")
foreach(entry ${gv_fuzz_targets})
  string(REGEX MATCH "^[a-z_]+" name "${entry}")
  string(REGEX REPLACE "^[a-z_]+: " "" library "${entry}")
  list(APPEND gv_fuzz_names ${name})
  add_executable(fuzz-${name} ${name}.cpp)
  target_compile_options(fuzz-${name} PRIVATE ${GV_WARNINGS})
  target_link_libraries(fuzz-${name} PRIVATE gv_fuzz ${library})
  if(GV_FUZZ)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz-${name} PRIVATE replay.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz/${name} COMMAND fuzz-${name} ${inputs})
    set_tests_properties(fuzz/${name} PROPERTIES LABELS fuzz)
  endif()
endforeach()
# scripts/fuzz builds this one target to build them all.
list(TRANSFORM gv_fuzz_names PREPEND fuzz-)
add_custom_target(fuzz-all DEPENDS ${gv_fuzz_names})
