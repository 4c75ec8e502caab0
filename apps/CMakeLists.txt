# apps: the gspm command line. Parses flags and calls the libraries.
# The flags shared by every command that loads a scene, a library of their
# own so tests/apps/settings_test.cpp parses them as gspm does.
add_library(gspm_scene_flags STATIC scene_flags.cpp)
target_include_directories(gspm_scene_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gspm_scene_flags PUBLIC gspm_engine gspm_gather gspm_photon CLI11::CLI11 TBB::tbb
                      PRIVATE gspm_options)
add_executable(gspm
  main.cpp
  bench_command.cpp
  integrators.cpp
  interrupt.cpp
  compare_command.cpp
  diff_command.cpp
  render_command.cpp
  output_checks.cpp
  reference_command.cpp
  stability_command.cpp
  sweep_command.cpp
  tables_command.cpp
)
target_include_directories(gspm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gspm PRIVATE gspm_scene_flags gspm_engine gspm_photon gspm_gather gspm_verify CLI11::CLI11 TBB::tbb gspm_options)
# gspm sweep finds verify/plot_sweep.py in the source tree (--plot-script overrides):
# gspm runs from its build tree and has no install step.
target_compile_definitions(gspm PRIVATE GSPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
