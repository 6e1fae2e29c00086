brink_add_test(band_tests LINKS brink_band SOURCES block_grid_test.cpp)
