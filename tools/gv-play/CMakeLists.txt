pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# The control (graph playback, cameras as matrices, loading) builds without OpenGL so that unit tests
# run anywhere; the renderer and the window need a GL context.
gv_add_library(gv_play_control SOURCES control.cpp content.cpp view.cpp
  LIBS gv_format_motion_graph gv_format_geometry_video gv_root_placement)
gv_add_library(gv_play SOURCES renderer.cpp recorder.cpp window.cpp player.cpp
  LIBS gv_play_control gv_format_ffv1 gv_format_png gv_format_rig glfw PkgConfig::EPOXY PkgConfig::LIBAV opencv_core opencv_imgproc)
gv_add_tool(SOURCES main.cpp LIBS gv_play)
