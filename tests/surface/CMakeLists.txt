brink_add_test(surface_tests normals_test.cpp)
