# crewsim::physics — every SPRINT model (Filippeschi & Ruffaldi 2013) plus the crew-boat
# coupling and the closed-loop synthetic rower. Links Eigen and SUNDIALS only: no DDS here.
file(GLOB CREWSIM_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(crewsim_physics STATIC ${CREWSIM_PHYSICS_SOURCES})
add_library(crewsim::physics ALIAS crewsim_physics)
target_include_directories(crewsim_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crewsim_physics
  PUBLIC crewsim::util Eigen3::Eigen
  PRIVATE crewsim_warnings SUNDIALS::arkode SUNDIALS::nvecserial)
