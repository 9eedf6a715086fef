gv_add_unit_test(test_libshared SOURCES
  atomic_output_test.cpp
  cli_test.cpp
  error_test.cpp
  parallel_for_test.cpp
  point_mesh_distance_test.cpp
  LIBS gv_cli
)
gv_add_unit_test(test_camera SOURCES camera_test.cpp LIBS opencv_core opencv_calib3d)
gv_add_unit_test(test_mesh_topology SOURCES mesh_topology_test.cpp mesh_arrays_test.cpp LIBS gv_format_mesh)
add_dependencies(test_mesh_topology gv-testgen)
gv_add_unit_test(test_octahedral SOURCES octahedral_test.cpp geometry_image_normals_test.cpp octahedral_grid_test.cpp
  octahedral_pyramid_test.cpp canonical_directions_test.cpp)
gv_add_unit_test(test_spherical SOURCES sphere_embedding_test.cpp sphere_locator_test.cpp LIBS gv_format_mesh)
gv_add_unit_test(test_camera_colour SOURCES camera_colour_test.cpp LIBS gv_camera_colour)
gv_add_unit_test(test_raster SOURCES raster_test.cpp LIBS gv_raster)
gv_add_unit_test(test_visual_hull SOURCES visual_hull_test.cpp LIBS gv_visual_hull)
