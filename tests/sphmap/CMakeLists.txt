gv_add_unit_test(sphmap_test SOURCES sphmap_test.cpp LIBS gv_sphmap gv_synth gv_format_mesh)
