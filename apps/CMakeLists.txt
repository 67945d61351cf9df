add_subdirectory(runner)
add_subdirectory(sweep)
add_subdirectory(opspace)
