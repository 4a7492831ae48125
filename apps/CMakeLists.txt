add_subdirectory(visorder)
