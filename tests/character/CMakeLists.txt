# scripts/character.mk on a tiny synthetic capture: outputs, rebuilds after a change, a failing frame.
add_test(NAME character/makefile COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(character/makefile PROPERTIES LABELS integration TIMEOUT 300)
