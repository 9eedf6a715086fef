gv_add_library(gv_diff SOURCES diff.cpp mesh_diff.cpp LIBS gv_format_mesh)
gv_add_tool(SOURCES main.cpp LIBS gv_diff)
