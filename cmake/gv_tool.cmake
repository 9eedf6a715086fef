# gv_add_tool(SOURCES main.cpp ... [LIBS lib ...])
# Declares the tool named after the calling folder (tools/gv-NAME): the binary, its man page
# (man/gv-NAME.1.scd through scdoc), install rules, the test that --help and the man page name the same
# long options, and one ctest entry per golden case in tests/gv-NAME/<case>/.
set(GV_WARNINGS -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)

function(gv_add_tool)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  get_filename_component(name ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GV_WARNINGS})
  target_link_libraries(${name} PRIVATE gv_cli ${ARG_LIBS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  set(scd ${PROJECT_SOURCE_DIR}/man/${name}.1.scd)
  if(NOT EXISTS ${scd})
    message(FATAL_ERROR "${name}: man page ${scd} is missing")
  endif()
  set(page ${PROJECT_BINARY_DIR}/man/${name}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND ${SCDOC} < ${scd} > ${page}
    DEPENDS ${scd} VERBATIM)
  add_custom_target(${name}-man ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

  add_test(NAME ${name}/manpage
    COMMAND ${PROJECT_SOURCE_DIR}/tests/check-manpage $<TARGET_FILE:${name}> ${scd})

  file(GLOB cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}/*/cmd)
  foreach(cmd ${cases})
    get_filename_component(case_dir ${cmd} DIRECTORY)
    get_filename_component(case ${case_dir} NAME)
    add_test(NAME ${name}/${case}
      COMMAND ${PROJECT_SOURCE_DIR}/tests/golden/run-case ${case_dir} ${PROJECT_BINARY_DIR}/bin)
    set_tests_properties(${name}/${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS golden)
  endforeach()
endfunction()

# gv_add_library(NAME SOURCES ... [LIBS ...]): a module library under formats/ or a tool's stage library.
function(gv_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GV_WARNINGS})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC gv_shared ${ARG_LIBS})
endfunction()

# gv_add_unit_test(NAME SOURCES ... LIBS ...): one GoogleTest binary, each test a ctest entry.
function(gv_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GV_WARNINGS})
  target_link_libraries(${name} PRIVATE gv_shared ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
