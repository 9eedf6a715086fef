gv_add_tool(SOURCES main.cpp LIBS gv_match gv_format_geometry_image)
