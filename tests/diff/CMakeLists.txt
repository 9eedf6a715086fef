gv_add_unit_test(test_gv_diff SOURCES diff_test.cpp LIBS gv_diff)
