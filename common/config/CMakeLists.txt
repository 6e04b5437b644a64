# crewsim::config — crew files (YAML) and recorded rig files (CSV) into physics inputs.
add_library(crewsim_config STATIC src/crew_config.cc src/rig_file.cc)
add_library(crewsim::config ALIAS crewsim_config)
target_include_directories(crewsim_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crewsim_config PUBLIC crewsim::physics PRIVATE yaml-cpp crewsim_warnings)
