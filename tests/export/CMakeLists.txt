gv_add_unit_test(test_export SOURCES export_test.cpp LIBS gv_export)
# The files as the Khronos validator and Blender see them (skipped, with the reason, where either is
# absent: scripts/setup --full installs them).
foreach(check validator blender)
  add_test(NAME export/${check} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run ${check} ${PROJECT_BINARY_DIR})
  set_tests_properties(export/${check} PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
