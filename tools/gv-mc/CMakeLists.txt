gv_add_library(gv_mc SOURCES marching_cubes.cpp)
