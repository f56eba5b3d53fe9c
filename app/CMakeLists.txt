add_subdirectory(btvol)
