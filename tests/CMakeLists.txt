add_library(motid_test_support STATIC support/random_state.cc support/finite_difference.cc
  support/malloc_counter.cc)
add_library(motid::test_support ALIAS motid_test_support)
target_include_directories(motid_test_support PUBLIC support)
target_link_libraries(motid_test_support PUBLIC motid::model PRIVATE motid_build_options)

find_package(orocos_kdl REQUIRED)
add_library(motid_kdl_support STATIC support/kdl_chain.cc)
add_library(motid::kdl_support ALIAS motid_kdl_support)
target_include_directories(motid_kdl_support PUBLIC support ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(motid_kdl_support PUBLIC motid::model ${orocos_kdl_LIBRARIES}
                      PRIVATE motid_build_options)

find_package(Ceres REQUIRED)
add_library(motid_autodiff_support INTERFACE)
add_library(motid::autodiff_support ALIAS motid_autodiff_support)
target_include_directories(motid_autodiff_support INTERFACE support)
target_link_libraries(motid_autodiff_support INTERFACE motid::model Ceres::ceres)
