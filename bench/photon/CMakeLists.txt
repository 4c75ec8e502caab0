# photon benchmarks (issue 3): photon tracing vs a raw Embree loop, PhotonMap
# build and k-NN vs raw nanoflann, RadianceLookup, all in one run.
gspm_benchmark(photon_bench photon_bench.cpp LIBS gspm_photon)
# the final gather's visibility and photon-radiance lookup, apart (issue 4)
gspm_benchmark(final_gather_bench final_gather_bench.cpp LIBS gspm_photon)
