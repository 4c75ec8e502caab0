# apps: the gspm command line. Parses flags and calls the libraries.
add_executable(gspm main.cpp)
target_link_libraries(gspm PRIVATE gspm_engine gspm_photon gspm_gather CLI11::CLI11 gspm_options)
