gv_add_library(gv_match SOURCES match.cpp spherical_matching.cpp target_index.cpp
  LIBS gv_format_geometry_image)
gv_add_tool(SOURCES main.cpp LIBS gv_match gv_format_geometry_image)
