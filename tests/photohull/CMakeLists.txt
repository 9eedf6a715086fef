gv_add_unit_test(test_photohull SOURCES photo_hull_test.cpp LIBS gv_photohull gv_hull)
