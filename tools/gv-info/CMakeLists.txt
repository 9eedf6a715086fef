gv_add_library(gv_info SOURCES info.cpp LIBS gv_format_mesh gv_format_volume gv_format_rig
  gv_format_geometry_image gv_format_geometry_video gv_format_motion_graph)
gv_add_tool(SOURCES main.cpp LIBS gv_info)
