gv_add_library(gv_hull SOURCES visual_hull.cpp LIBS gv_format_rig opencv_core opencv_imgproc)
gv_add_tool(SOURCES main.cpp LIBS gv_hull gv_format_capture gv_format_voxel_volume)
