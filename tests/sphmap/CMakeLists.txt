gv_add_unit_test(sphmap_test SOURCES sphmap_test.cpp LIBS gv_sphmap gv_synth gv_format_mesh)
# The measuring half of scripts/bench-sphmap: reference maps' figures, the actor ladder, body parts.
add_executable(sphmap_bench sphmap_bench.cpp)
target_compile_options(sphmap_bench PRIVATE ${GV_WARNINGS})
target_link_libraries(sphmap_bench PRIVATE gv_sphmap gv_synth gv_format_mesh)
