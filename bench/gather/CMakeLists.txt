# gather benchmarks (issue 4): microseconds per gather point, projection
# against rays, per sample count, on the Cornell box.
# gspm_photon: the box's photon keys (tests/gather/test_scenes.hpp loads it with every part's list).
gspm_benchmark(gather_bench gather_bench.cpp LIBS gspm_gather gspm_photon)
# The projection gather alone at fixed points of a scene file (callgrind's
# instruction counts in docs/gather.md).
gspm_benchmark(gather_points gather_points.cpp LIBS gspm_gather gspm_photon)
