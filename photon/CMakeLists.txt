# photon: photon tracing, photon maps, estimates (issue 3). Placeholder.
add_library(gspm_photon INTERFACE)
target_link_libraries(gspm_photon INTERFACE gspm_engine)
