add_library(motid_test_support STATIC support/random_state.cc support/finite_difference.cc
  support/malloc_counter.cc)
add_library(motid::test_support ALIAS motid_test_support)
target_include_directories(motid_test_support PUBLIC support)
target_link_libraries(motid_test_support PUBLIC motid::model PRIVATE motid_build_options)
