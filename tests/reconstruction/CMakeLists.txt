gv_add_unit_test(test_reconstruction SOURCES accuracy_test.cpp LIBS gv_synth gv_hull gv_mc gv_photohull gv_format_capture)
gv_add_unit_test(test_real_reconstruction SOURCES real_test.cpp
  LIBS gv_import gv_key gv_hull gv_mc gv_mc_colour gv_surface_view gv_format_capture)
