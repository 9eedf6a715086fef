gv_add_unit_test(test_synth SOURCES synth_test.cpp LIBS gv_synth)
