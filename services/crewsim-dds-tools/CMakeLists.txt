# crewsim-dds-tools: topics / echo / pub / discovery-server over either DDS backend.
if(TARGET crewsim::transport)
  add_executable(crewsim-dds-tools main.cc)
  target_link_libraries(crewsim-dds-tools PRIVATE crewsim::transport crewsim::transport_backends
    crewsim_warnings)
endif()
