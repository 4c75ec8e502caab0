# photon: photon emission and tracing, photon maps (nanoflann), estimates,
# precomputed irradiance and the "photon" integrator (issue 3).
add_library(gspm_photon
  irradiance_lookup.cpp
  pass_plan.cpp
  photon_gather_radiance.cpp
  photon_integrator.cpp
  photon_map.cpp
  photon_maps.cpp
  photon_radiance_source.cpp
  photon_render_settings.cpp
  photon_tracer.cpp
  precomputed_irradiance.cpp
  render_settings_table.cpp
)
target_link_libraries(gspm_photon
  PUBLIC gspm_engine gspm_gather nanoflann::nanoflann TBB::tbb
  PRIVATE gspm_options)
# The final gather's radiance lookup has an AVX2 + FMA kernel (GSPM_TARGET_V3)
# beside the portable one, chosen at run time (gather/cpu_isa.hpp).
set_source_files_properties(photon_gather_radiance.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
