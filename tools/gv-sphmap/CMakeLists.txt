gv_add_library(gv_sphmap
  SOURCES density.cpp kernel.cpp map_quality.cpp progressive_mesh.cpp repair.cpp sphmap.cpp stretch.cpp vertex_rings.cpp
  LIBS OpenMeshCore OpenMeshTools)
gv_add_tool(SOURCES main.cpp LIBS gv_sphmap gv_format_mesh)
