add_subdirectory(runner)
add_subdirectory(opspace)
