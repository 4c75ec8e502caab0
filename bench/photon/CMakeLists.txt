# photon benchmarks (issue 3)
