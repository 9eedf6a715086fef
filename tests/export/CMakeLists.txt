gv_add_unit_test(test_export SOURCES export_test.cpp LIBS gv_export)
