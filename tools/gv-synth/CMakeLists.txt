gv_add_library(gv_synth SOURCES
  actor.cpp
  marching_tetrahedra.cpp
  motion.cpp
  performance.cpp
  pose.cpp
  render.cpp
  studio.cpp
  synth.cpp
  texture.cpp
  LIBS gv_format_rig gv_format_mesh gv_format_capture gv_raster opencv_core)
gv_add_tool(SOURCES main.cpp LIBS gv_synth)
