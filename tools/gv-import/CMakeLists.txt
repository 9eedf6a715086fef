gv_add_library(gv_import SOURCES import.cpp LIBS gv_format_rig gv_format_capture opencv_imgproc)
gv_add_tool(SOURCES main.cpp LIBS gv_import)
