# What crashsweep installs, and the same files staged into the build tree's share/crashsweep/
# (see the layout library, common/layout): the model data (the ride model's inside it, as
# model/planar), the shipped jobs and the Cyclone DDS configurations.

set(crashsweep_staged_share ${PROJECT_BINARY_DIR}/${CRASHSWEEP_SHARE_DIR})
# source folder -> folder under share/crashsweep/
set(crashsweep_share_folders
  "common/sim/data=model"
  "common/planar/data=model/planar"
  "jobs=jobs"
  "deploy/cyclonedds=cyclonedds")

set(crashsweep_stage_commands)
set(crashsweep_stage_inputs)
foreach(entry IN LISTS crashsweep_share_folders)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${from}/*)
  list(APPEND crashsweep_stage_inputs ${files})
  # a file deleted from the source is deleted from the stage too: each folder is copied afresh
  # (the model folder's copy is made first; planar/ is then copied into it)
  list(APPEND crashsweep_stage_commands
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/${from} ${crashsweep_staged_share}/${to})
  install(DIRECTORY ${from}/ DESTINATION ${CRASHSWEEP_SHARE_DIR}/${to} COMPONENT runtime)
endforeach()
set(crashsweep_stage_stamp ${PROJECT_BINARY_DIR}/crashsweep-share.stamp)
add_custom_command(OUTPUT ${crashsweep_stage_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${crashsweep_staged_share}
  ${crashsweep_stage_commands}
  COMMAND ${CMAKE_COMMAND} -E touch ${crashsweep_stage_stamp}
  DEPENDS ${crashsweep_stage_inputs}
  COMMENT "Staging the model data, jobs and Cyclone configurations into ${CRASHSWEEP_SHARE_DIR}"
  VERBATIM)
add_custom_target(crashsweep_share ALL DEPENDS ${crashsweep_stage_stamp})

install(TARGETS crashsweep crashsweep-coordinator crashsweep-worker
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# every program that reads the data links the layout library: its data are staged before it runs
add_dependencies(crashsweep_layout crashsweep_share)

# the system services (systemd looks in <prefix>/lib/systemd/system for /usr and /usr/local)
install(FILES deploy/systemd/crashsweep-coordinator.service deploy/systemd/crashsweep-worker@.service
  DESTINATION lib/systemd/system COMPONENT runtime)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# `cpack -G DEB`: one Debian package of the programs, the data and the units, installed under /usr;
# its Depends are what dpkg-shlibdeps finds the programs linked against
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME crashsweep)
set(CPACK_PACKAGE_VENDOR "crashsweep")
set(CPACK_PACKAGE_CONTACT "crashsweep developers <crashsweep@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "parametric crash studies of motorcyclists and pedestrians on a pool of workers")
set(CPACK_PACKAGE_DESCRIPTION
  "A 15-segment human body on ODE rides a motorcycle into a vehicle, then the road; sweep jobs are
expanded by a coordinator and run by workers over Cyclone DDS, with head and chest injury criteria
(HIC15, 3 ms clip) kept in a SQLite store.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "file:///usr/share/doc/crashsweep/README.md")
include(CPack)
