add_subdirectory(analyze)
add_subdirectory(console)
