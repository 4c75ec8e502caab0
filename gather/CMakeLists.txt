# gather: the final gather (issues 4, 5) -- sample sets on the gradient space
# (geodesic dome, Sillion & Puech, random, Poisson disc),
# the gradient-space projection gather, the ray gather, the radiance gathered
# at the hits, and the A/B comparison behind `gspm compare`.
add_library(gspm_gather
  bin_grid.cpp
  convex_solids.cpp
  cpu_isa.cpp
  gather.cpp
  gather_comparison.cpp
  gather_settings.cpp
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
# The projection's kernels are compiled twice within their files, for
# x86-64 and (GSPM_TARGET_V3, cpu_isa.hpp) for x86-64-v3, and chosen at run
# time, so the library itself is built for plain x86-64 (docs/gather.md,
# "Instruction sets").
# 32- and 64-byte vector types in internal functions: the ABI note is moot.
target_compile_options(gspm_gather PRIVATE -Wno-psabi)
