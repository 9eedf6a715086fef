gv_add_library(gv_video SOURCES clip.cpp LIBS gv_format_geometry_video)
gv_add_tool(SOURCES main.cpp LIBS gv_video)
