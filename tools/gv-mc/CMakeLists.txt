gv_add_library(gv_mc SOURCES genus_zero.cpp marching_cubes.cpp surface.cpp LIBS OpenMeshCore)
gv_add_library(gv_mc_colour SOURCES vertex_colour.cpp LIBS gv_camera_colour OpenMeshCore)
gv_add_tool(SOURCES main.cpp LIBS gv_mc gv_mc_colour gv_format_mesh gv_format_voxel_volume gv_format_capture)
