brink_add_test(curve_tests LINKS brink_curve brink_io brink_hpr brink_surface SOURCES band_grid_test.cpp curve_shapes_test.cpp curve_frames_test.cpp curve_input_test.cpp curve_measures_test.cpp
               curve_output_test.cpp)
