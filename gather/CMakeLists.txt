# gather: the final gather (issues 4, 5) -- sample sets on the gradient space
# (geodesic dome, Sillion & Puech, random, Poisson disc),
# the gradient-space projection gather, the ray gather, the radiance gathered
# at the hits, and the A/B comparison behind `gspm compare`.
add_library(gspm_gather
  bin_grid.cpp
  gather.cpp
  gather_comparison.cpp
  geodesic_dome.cpp
  gradient_space_gather.cpp
  polygon_hierarchy.cpp
  polygon_soup.cpp
  hit_radiance.cpp
  lambert.cpp
  line_tables.cpp
  random_sets.cpp
  ray_gather.cpp
  sample_set.cpp
  sample_set_factory.cpp
  sillion_puech.cpp
)
target_link_libraries(gspm_gather PUBLIC gspm_engine PRIVATE gspm_options)
# The projection rasterises 8 sample lines at once with vector extensions;
# with AVX2 that is one register (measured on the Cornell box: 122k instead
# of 192k instructions per gather point at 2113 samples, 16 instead of 26 us).
# x86-64-v3 (AVX2, FMA; every x86-64 server since ~2015) only for this
# library's own sources; switch off for older machines.
option(GSPM_GATHER_X86_64_V3 "Compile gspm_gather for x86-64-v3 (AVX2)" ON)
if(GSPM_GATHER_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(gspm_gather PRIVATE -march=x86-64-v3)
endif()
# 32- and 64-byte vector types in internal functions: the ABI note is moot.
target_compile_options(gspm_gather PRIVATE -Wno-psabi)
