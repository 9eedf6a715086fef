# One library per file format (gv_format_NAME), each with its round-trip tests in tests/formats/.
gv_add_library(gv_format_motion_graph SOURCES motion_graph.cpp LIBS nlohmann_json::nlohmann_json)
gv_add_library(gv_format_rig SOURCES rig.cpp LIBS opencv_core opencv_imgcodecs)
gv_add_library(gv_format_capture SOURCES capture.cpp LIBS gv_format_rig opencv_core opencv_imgcodecs opencv_imgproc PkgConfig::LIBAV)
gv_add_library(gv_format_mesh SOURCES mesh.cpp LIBS OpenMeshCore)
gv_add_library(gv_format_geometry_image SOURCES geometry_image.cpp LIBS OpenImageIO::OpenImageIO)
gv_add_library(gv_format_geometry_video SOURCES geometry_video.cpp LIBS gv_format_geometry_image PkgConfig::LIBAV)
gv_add_library(gv_format_volume SOURCES volume.cpp LIBS OpenVDB::openvdb)
gv_add_library(gv_format_voxel_volume SOURCES voxel_volume.cpp LIBS gv_format_volume)
