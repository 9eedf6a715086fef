# gv-testgen: generators of test inputs. Each generator is one source file here; add it to the list.
add_executable(gv-testgen
  ball.cpp
  diff.cpp
  geometry_image.cpp
  image.cpp
  limbs.cpp
  main.cpp
  mesh.cpp
  play_graph.cpp
  registry.cpp
  remesh.cpp
  rig.cpp
  synth_clip.cpp
  volume.cpp
)
target_compile_options(gv-testgen PRIVATE ${GV_WARNINGS})
target_link_libraries(gv-testgen PRIVATE gv_shared)
target_link_libraries(gv-testgen PRIVATE gv_format_mesh)
target_link_libraries(gv-testgen PRIVATE gv_format_rig)
target_link_libraries(gv-testgen PRIVATE gv_format_geometry_image)
target_link_libraries(gv-testgen PRIVATE gv_format_geometry_video)
target_link_libraries(gv-testgen PRIVATE gv_format_volume)
target_link_libraries(gv-testgen PRIVATE opencv_imgcodecs opencv_imgproc)
target_link_libraries(gv-testgen PRIVATE gv_format_voxel_volume)
target_link_libraries(gv-testgen PRIVATE gv_remesh)
target_link_libraries(gv-testgen PRIVATE gv_format_motion_graph)
target_link_libraries(gv-testgen PRIVATE gv_synth gv_sphmap)
