add_subdirectory(analyze)
add_subdirectory(console)
add_subdirectory(archive)
add_subdirectory(web)
