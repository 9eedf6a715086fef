gv_add_library(gv_hull SOURCES visual_hull.cpp LIBS gv_format_rig opencv_core opencv_imgproc)
