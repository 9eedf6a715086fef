gv_add_unit_test(test_key SOURCES key_test.cpp LIBS gv_key gv_synth opencv_imgcodecs opencv_imgproc)
