gv_add_unit_test(test_mc SOURCES marching_cubes_test.cpp LIBS gv_mc)
gv_add_unit_test(test_mc_genus_zero SOURCES genus_zero_test.cpp LIBS gv_mc)
