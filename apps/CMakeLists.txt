add_subdirectory(opspace)
