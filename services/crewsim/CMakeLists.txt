# `crewsim`: the project's one command-line tool. main.cc dispatches to
# subcommands; each lives in its own file and its logic in a library.
add_executable(crewsim main.cc simulate_command.cc rig_setup_command.cc cli_args.cc)
target_link_libraries(crewsim PRIVATE crewsim::sim crewsim::session crewsim_warnings)
if(TARGET crewsim::transport_cli)
  target_link_libraries(crewsim PRIVATE crewsim::transport_cli)
  target_compile_definitions(crewsim PRIVATE CREWSIM_HAVE_TRANSPORT=1)
endif()
if(TARGET crewsim::apps)
  target_link_libraries(crewsim PRIVATE crewsim::apps)
  target_compile_definitions(crewsim PRIVATE CREWSIM_HAVE_APPS=1)
endif()
install(TARGETS crewsim RUNTIME DESTINATION bin)
