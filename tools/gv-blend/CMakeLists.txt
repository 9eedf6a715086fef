gv_add_library(gv_blend SOURCES blend.cpp frame_blend.cpp seam.cpp
  LIBS gv_match gv_root_placement gv_format_geometry_video gv_format_motion_graph gv_format_rig)
gv_add_tool(SOURCES main.cpp LIBS gv_blend)
