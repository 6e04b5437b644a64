add_subdirectory(util)
add_subdirectory(physics)
add_subdirectory(config)
add_subdirectory(sim)
