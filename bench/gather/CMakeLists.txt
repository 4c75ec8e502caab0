# gather benchmarks (issue 4): microseconds per gather point, projection
# against rays, per sample count, on the Cornell box.
# gspm_photon: the box's photon keys (tests/gather/test_scenes.hpp loads it with every part's list).
gspm_benchmark(gather_bench gather_bench.cpp LIBS gspm_gather gspm_photon)
