# Benchmarks (Google Benchmark). Never run by ctest: speed is reported as
# ratios measured in one run, not asserted.
