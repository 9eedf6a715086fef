# Every writing tool killed at many moments, on a full disk and into a folder it cannot write.
add_test(NAME faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(faults PROPERTIES LABELS faults)
