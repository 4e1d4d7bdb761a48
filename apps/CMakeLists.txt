add_subdirectory(motid)
