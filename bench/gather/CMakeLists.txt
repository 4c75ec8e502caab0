# gather benchmarks (issue 4)
