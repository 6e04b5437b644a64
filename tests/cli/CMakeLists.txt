# Command-line tests: the real crewsim binary, its exit codes, messages and files.
add_test(NAME cli.simulate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli_test.sh $<TARGET_FILE:crewsim>)
set_tests_properties(cli.simulate PROPERTIES TIMEOUT 300)
