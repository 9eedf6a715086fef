gv_add_library(gv_remesh
  SOURCES colour_fill.cpp fit.cpp relax.cpp remesh.cpp truth_material.cpp
  LIBS gv_format_geometry_image gv_format_mesh OpenMeshCore)
gv_add_library(gv_remesh_colour SOURCES colour.cpp LIBS gv_remesh gv_camera_colour gv_format_capture)
gv_add_tool(SOURCES main.cpp LIBS gv_remesh gv_remesh_colour gv_format_mesh gv_format_capture gv_format_geometry_image)
