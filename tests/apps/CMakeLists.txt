# The gspm command line, run as a user runs it.
gspm_test(cli_test cli_test.cpp LIBS gspm_verify)
add_dependencies(cli_test gspm)
# `gspm bench gather` on two small scenes (a quick run, not a timing).
gspm_test(bench_command_test bench_command_test.cpp LIBS gspm_engine)
add_dependencies(bench_command_test gspm)
# `gspm diff` and render --reference (issue 13), run as a user runs them.
gspm_test(diff_command_test diff_command_test.cpp LIBS gspm_engine)
add_dependencies(diff_command_test gspm)
# `gspm sweep` (issue 13) on a 32x32 case: files, --resume, a failing run, seeds, bad flags, the page.
gspm_test(sweep_command_test sweep_command_test.cpp LIBS gspm_engine)
add_dependencies(sweep_command_test gspm)
# `gspm reference`: bad input, a render then a cache hit, -o.
gspm_test(reference_command_test reference_command_test.cpp LIBS gspm_engine)
add_dependencies(reference_command_test gspm)
# Outputs that cannot be written (found before the render), a full disk, and
# Ctrl-C / SIGTERM before, during and after the render (issue 14).
gspm_test(output_failure_test output_failure_test.cpp LIBS gspm_engine)
add_dependencies(output_failure_test gspm)
# Every render setting's range, the same from the scene file and the flags (issue 15).
gspm_test(settings_test settings_test.cpp LIBS gspm_scene_flags)
