gv_add_library(gv_import SOURCES import.cpp LIBS gv_format_calibration gv_format_capture gv_visual_hull opencv_imgproc)
gv_add_tool(SOURCES main.cpp LIBS gv_import)
