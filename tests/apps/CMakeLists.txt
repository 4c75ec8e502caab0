# The gspm command line, run as a user runs it.
gspm_test(cli_test cli_test.cpp LIBS gspm_engine)
add_dependencies(cli_test gspm)
