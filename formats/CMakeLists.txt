# One library per file format (gv_format_NAME), each with its round-trip tests in tests/formats/.
gv_add_library(gv_format_motion_graph SOURCES motion_graph.cpp LIBS nlohmann_json::nlohmann_json)
