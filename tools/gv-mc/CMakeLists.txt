gv_add_library(gv_mc SOURCES genus_zero.cpp marching_cubes.cpp surface.cpp LIBS OpenMeshCore)
gv_add_tool(SOURCES main.cpp LIBS gv_mc gv_format_mesh gv_format_voxel_volume)
