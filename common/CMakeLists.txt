add_subdirectory(criteria)
add_subdirectory(channels)
add_subdirectory(sim)
