add_library(gv_shared STATIC
  atomic_output.cpp
  camera.cpp
  canonical_directions.cpp
  floor_frame.cpp
  context.cpp
  error.cpp
  geometry_image_normals.cpp
  lod_levels.cpp
  memory_check.cpp
  mesh_arrays.cpp
  mesh_topology.cpp
  octahedral.cpp
  octahedral_grid.cpp
  octahedral_pyramid.cpp
  octahedral_subdivide.cpp
  octahedral_representative.cpp
  point_mesh_distance.cpp
  progress.cpp
  read_text.cpp
  sphere_embedding.cpp
  sphere_locator.cpp
  stats.cpp
)
target_compile_options(gv_shared PRIVATE ${GV_WARNINGS})
target_compile_definitions(gv_shared PRIVATE GV_VERSION="${PROJECT_VERSION}")
target_include_directories(gv_shared PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gv_shared PUBLIC nlohmann_json::nlohmann_json TBB::tbb Eigen3::Eigen
  Threads::Threads)
target_link_libraries(gv_shared PUBLIC OpenMeshCore)
# The command line, for the tools' mains only (gv_add_tool links it): algorithms and formats read the
# Context (context.h) and never see CLI11.
add_library(gv_cli STATIC cli.cpp)
target_compile_options(gv_cli PRIVATE ${GV_WARNINGS})
target_compile_definitions(gv_cli PRIVATE GV_VERSION="${PROJECT_VERSION}")
target_link_libraries(gv_cli PUBLIC gv_shared CLI11::CLI11)
gv_add_library(gv_raster SOURCES raster.cpp)
gv_add_library(gv_camera_colour SOURCES camera_colour.cpp visibility.cpp LIBS gv_raster opencv_core)
gv_add_library(gv_surface_view SOURCES surface_view.cpp LIBS gv_raster opencv_core)
gv_add_library(gv_visual_hull SOURCES visual_hull.cpp LIBS opencv_core)
# The paper's spherical matching (gv-match, gv-blend).
gv_add_library(gv_match SOURCES geometry_image_match.cpp spherical_matching.cpp spherical_matching_index.cpp
  LIBS gv_format_geometry_image)
gv_add_library(gv_root_placement SOURCES root_placement.cpp LIBS gv_format_motion_graph)
