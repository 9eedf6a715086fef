gv_add_library(gv_key SOURCES key.cpp LIBS opencv_core opencv_imgproc)
gv_add_library(gv_key_files SOURCES key_files.cpp LIBS gv_key gv_format_capture)
gv_add_tool(SOURCES main.cpp LIBS gv_key_files)
