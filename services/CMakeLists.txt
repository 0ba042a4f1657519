add_subdirectory(cli)
add_subdirectory(worker)
add_subdirectory(coordinator)
