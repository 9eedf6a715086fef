gv_add_unit_test(remesh_test SOURCES remesh_test.cpp LIBS gv_remesh)
