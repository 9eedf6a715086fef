gv_add_unit_test(test_play_control SOURCES control_test.cpp LIBS gv_play_control)
# The render test needs a display with OpenGL 3.3: it runs under xvfb-run and skips (77) without one.
add_executable(test_play_render render_test.cpp)
target_compile_options(test_play_render PRIVATE ${GV_WARNINGS})
target_link_libraries(test_play_render PRIVATE gv_play GTest::gtest)
target_compile_definitions(test_play_render PRIVATE GV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME play/render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/under-xvfb $<TARGET_FILE:test_play_render>)
set_tests_properties(play/render PROPERTIES SKIP_RETURN_CODE 77)
