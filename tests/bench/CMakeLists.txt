# Benchmarks (built with CREWSIM_BUILD_BENCHMARKS=ON).
if(TARGET crewsim::transport)
  add_executable(bench_transport bench_transport.cc)
  target_link_libraries(bench_transport PRIVATE crewsim::transport crewsim::transport_backends
    crewsim_warnings)
endif()
