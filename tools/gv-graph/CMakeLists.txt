gv_add_library(gv_graph
  SOURCES clip_samples.cpp cycle.cpp graph.cpp heel_strikes.cpp join.cpp root_motion.cpp
          shape_histogram.cpp
  LIBS gv_format_geometry_video gv_format_motion_graph gv_format_rig)
gv_add_tool(SOURCES main.cpp LIBS gv_graph)
