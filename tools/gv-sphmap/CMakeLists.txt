gv_add_library(gv_sphmap
  SOURCES density.cpp kernel.cpp map_quality.cpp progressive_mesh.cpp sphmap.cpp
  LIBS OpenMeshCore OpenMeshTools)
