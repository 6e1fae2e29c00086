brink_add_test(methods_tests LINKS brink_methods SOURCES
  number_density_test.cpp
  muller_test.cpp he_test.cpp orthmann_test.cpp marrone_test.cpp
  threads_test.cpp errors_test.cpp)
