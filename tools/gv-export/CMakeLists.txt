gv_add_library(gv_export SOURCES export.cpp frame_mesh.cpp glb.cpp
  LIBS gv_format_geometry_video gv_format_motion_graph gv_format_png opencv_core)
gv_add_tool(SOURCES main.cpp LIBS gv_export)
