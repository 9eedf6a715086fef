gv_add_unit_test(test_hull SOURCES visual_hull_test.cpp LIBS gv_hull)
