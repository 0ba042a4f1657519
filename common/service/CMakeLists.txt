# what the coordinator, the workers and the cli say to each other over DDS: the topics' samples as
# C++ values, and the model version both sides key cases by
file(READ ${PROJECT_SOURCE_DIR}/deploy/cyclonedds/loopback.xml CRASHSWEEP_LOOPBACK_XML)
configure_file(src/loopback_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/loopback_config.hpp @ONLY)
# the model version covers the code that computes a case: its sources are hashed at build time
set(model_sources "")
foreach(dir IN LISTS CRASHSWEEP_MODEL_SOURCE_DIRS)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${dir}/*")
  list(APPEND model_sources ${found})
endforeach()
list(FILTER model_sources EXCLUDE REGEX "/data/")
set(model_source_hash ${CMAKE_CURRENT_BINARY_DIR}/generated/model_source_hash.hpp)
add_custom_command(OUTPUT ${model_source_hash}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DDIRS=${CRASHSWEEP_MODEL_SOURCE_DIRS}"
    -DOUT=${model_source_hash} -P ${PROJECT_SOURCE_DIR}/cmake/HashSources.cmake
  DEPENDS ${model_sources} ${PROJECT_SOURCE_DIR}/cmake/HashSources.cmake
  COMMENT "Hashing the model's sources"
  VERBATIM)

add_library(crashsweep_service STATIC ${model_source_hash} src/messages.cpp src/model_version.cpp src/domain.cpp src/host.cpp
  src/dds_config.cpp src/known_names.cpp src/service_main.cpp src/stop_request.cpp src/pool_key.cpp
  src/replay_guard.cpp)
target_include_directories(crashsweep_service PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(crashsweep_service
  PUBLIC crashsweep_transport crashsweep_study CLI11::CLI11
  PRIVATE crashsweep_sim crashsweep_layout OpenSSL::Crypto fmt::fmt spdlog::spdlog)
crashsweep_apply_warnings(crashsweep_service)
