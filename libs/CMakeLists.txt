add_subdirectory(spatial)
add_subdirectory(model)
add_subdirectory(cmtm)
