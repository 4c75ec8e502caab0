# photon: photon emission and tracing, photon maps (nanoflann), estimates,
# precomputed irradiance and the "photon" integrator (issue 3).
add_library(gspm_photon
  pass_plan.cpp
  photon_gather_radiance.cpp
  photon_integrator.cpp
  photon_map.cpp
  photon_radiance_source.cpp
  photon_tracer.cpp
  precomputed_irradiance.cpp
)
target_link_libraries(gspm_photon
  PUBLIC gspm_engine gspm_gather nanoflann::nanoflann TBB::tbb
  PRIVATE gspm_options)
# The final gather's radiance lookup runs eight samples at a time with AVX2
# and FMA, under the same switch as gspm_gather (gather/CMakeLists.txt).
if(GSPM_GATHER_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(photon_gather_radiance.cpp PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v3;-Wno-psabi")
endif()
