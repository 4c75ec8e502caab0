# Benchmarks (Google Benchmark). Never run by ctest: speed is reported as
# ratios measured in one run, not asserted.
# gspm_benchmark(<name> <sources...> LIBS <libs...>)
function(gspm_benchmark name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark gspm_options)
  target_compile_definitions(${name} PRIVATE GSPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(engine)
add_subdirectory(photon)
add_subdirectory(gather)
