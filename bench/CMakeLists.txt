# Benchmark programs, run by scripts/bench. Each prints rows "name<TAB>value<TAB>unit" on stdout.
add_executable(geometry_video_bench geometry_video_bench.cpp)
target_compile_options(geometry_video_bench PRIVATE ${GV_WARNINGS})
target_link_libraries(geometry_video_bench PRIVATE gv_format_geometry_video)
add_executable(photohull_bench photohull_bench.cpp)
target_link_libraries(photohull_bench PRIVATE gv_hull gv_photohull gv_mc gv_camera_colour gv_format_capture gv_format_mesh)
add_executable(reconstruction_bench reconstruction_bench.cpp)
target_link_libraries(reconstruction_bench PRIVATE gv_hull gv_mc gv_mc_colour gv_surface_view gv_format_capture gv_format_mesh
  gv_format_voxel_volume opencv_imgcodecs)
add_executable(remesh_bench remesh_bench.cpp)
target_link_libraries(remesh_bench PRIVATE gv_remesh_colour gv_surface_view gv_sphmap gv_synth gv_diff gv_format_capture gv_format_mesh opencv_imgcodecs)
add_executable(match_error match_error.cpp)
target_compile_options(match_error PRIVATE ${GV_WARNINGS})
target_link_libraries(match_error PRIVATE gv_format_geometry_image)
