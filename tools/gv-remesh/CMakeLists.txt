gv_add_library(gv_remesh
  SOURCES octahedral_grid.cpp relax.cpp remesh.cpp sphere_locator.cpp
  LIBS gv_format_geometry_image OpenMeshCore)
gv_add_tool(SOURCES main.cpp LIBS gv_remesh gv_format_mesh gv_format_geometry_image)
