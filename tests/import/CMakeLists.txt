gv_add_unit_test(test_import SOURCES import_test.cpp LIBS gv_import gv_format_png)
