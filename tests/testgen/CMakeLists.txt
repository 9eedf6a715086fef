# gv-testgen: generators of test inputs. Each generator is one source file here; add it to the list.
add_executable(gv-testgen
  diff.cpp
  geometry_image.cpp
  limbs.cpp
  main.cpp
  mesh.cpp
  registry.cpp
  rig.cpp
  volume.cpp
)
target_compile_options(gv-testgen PRIVATE ${GV_WARNINGS})
target_link_libraries(gv-testgen PRIVATE gv_shared)
target_link_libraries(gv-testgen PRIVATE gv_format_mesh)
target_link_libraries(gv-testgen PRIVATE gv_format_rig)
target_link_libraries(gv-testgen PRIVATE gv_format_geometry_image)
target_link_libraries(gv-testgen PRIVATE gv_format_geometry_video)
target_link_libraries(gv-testgen PRIVATE gv_format_volume)
