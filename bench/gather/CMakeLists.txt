# gather benchmarks (issue 4): microseconds per gather point, projection
# against rays, per sample count, on the Cornell box.
gspm_benchmark(gather_bench gather_bench.cpp LIBS gspm_gather)
