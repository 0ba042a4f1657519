add_subdirectory(criteria)
add_subdirectory(channels)
