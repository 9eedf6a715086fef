gv_add_library(gv_photohull SOURCES photo_hull.cpp LIBS opencv_core)
gv_add_tool(SOURCES main.cpp LIBS gv_photohull gv_format_capture gv_format_voxel_volume)
