# gather: gradient-space projection and the ray gather (issue 4). Placeholder.
add_library(gspm_gather INTERFACE)
target_link_libraries(gspm_gather INTERFACE gspm_engine)
