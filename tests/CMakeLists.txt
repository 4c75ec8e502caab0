# Tests mirror the libraries: tests/<area>/<unit>_test.cpp.
# gspm_test(<name> <sources...> LIBS <libs...>) makes one GoogleTest program
# whose test cases ctest lists one by one.
function(gspm_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main gspm_options)
  target_compile_definitions(${name} PRIVATE GSPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GSPM_GSPM_BINARY="$<TARGET_FILE:gspm>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(engine)
add_subdirectory(photon)
add_subdirectory(gather)
add_subdirectory(apps)
add_subdirectory(verify)
