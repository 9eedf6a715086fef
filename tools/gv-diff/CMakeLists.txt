gv_add_library(gv_diff SOURCES diff.cpp image_diff.cpp mesh_diff.cpp
  LIBS gv_format_mesh gv_format_geometry_image gv_format_geometry_video)
gv_add_tool(SOURCES main.cpp LIBS gv_diff)
