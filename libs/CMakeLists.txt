add_subdirectory(spatial)
add_subdirectory(model)
add_subdirectory(cmtm)
add_subdirectory(bspline)
