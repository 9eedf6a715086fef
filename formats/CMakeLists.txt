# One library per file format (gv_format_NAME), each with its round-trip tests in tests/formats/.
gv_add_library(gv_format_motion_graph SOURCES motion_graph.cpp LIBS nlohmann_json::nlohmann_json)
gv_add_library(gv_format_png SOURCES png.cpp LIBS opencv_core PNG::PNG)
gv_add_library(gv_format_rig SOURCES rig.cpp LIBS gv_format_png opencv_core)
gv_add_library(gv_format_capture SOURCES capture.cpp frame_image.cpp
  LIBS gv_format_rig gv_format_png opencv_core opencv_imgproc ${CMAKE_DL_LIBS})
# JPEG, TIFF, DPX and EXR frames: OpenImageIO in a module that a capture loads when it meets one.
add_library(gv-frame-image MODULE frame_image_module.cpp)
set_target_properties(gv-frame-image PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/gv)
target_compile_options(gv-frame-image PRIVATE ${GV_WARNINGS})
target_link_libraries(gv-frame-image PRIVATE OpenImageIO::OpenImageIO)
install(TARGETS gv-frame-image LIBRARY DESTINATION lib/gv)
add_dependencies(gv_format_capture gv-frame-image)
target_include_directories(gv_format_capture PRIVATE $<TARGET_PROPERTY:PkgConfig::LIBAV,INTERFACE_INCLUDE_DIRECTORIES>)
gv_add_library(gv_format_mesh SOURCES mesh.cpp LIBS OpenMeshCore)
gv_add_library(gv_format_geometry_image SOURCES geometry_image.cpp LIBS OpenEXR::OpenEXR)
gv_add_library(gv_format_geometry_video SOURCES geometry_video.cpp LIBS gv_format_geometry_image PkgConfig::LIBAV)
gv_add_library(gv_format_volume SOURCES volume.cpp LIBS OpenVDB::openvdb)
gv_add_library(gv_format_voxel_volume SOURCES voxel_volume.cpp LIBS gv_format_volume)
