# One test binary per format module: a broken module does not stop the others' tests from building.
gv_add_unit_test(test_motion_graph SOURCES motion_graph_test.cpp LIBS gv_format_motion_graph)
gv_add_unit_test(test_geometry_image SOURCES geometry_image_test.cpp LIBS gv_format_geometry_image)
gv_add_unit_test(test_rig SOURCES rig_test.cpp LIBS gv_format_rig)
gv_add_unit_test(test_capture SOURCES capture_test.cpp LIBS gv_format_capture)
gv_add_unit_test(test_mesh SOURCES mesh_test.cpp LIBS gv_format_mesh)
add_dependencies(test_mesh gv-testgen)
gv_add_unit_test(test_geometry_video SOURCES geometry_video_test.cpp LIBS gv_format_geometry_video)
gv_add_unit_test(test_volume SOURCES volume_test.cpp LIBS gv_format_volume)
