brink_add_test(curve_tests band_grid_test.cpp curve_shapes_test.cpp curve_frames_test.cpp curve_input_test.cpp curve_measures_test.cpp
               curve_output_test.cpp)
