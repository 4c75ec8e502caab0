# 1M-triangle mesh load times by format (docs/scene-format.md).
gspm_benchmark(mesh_load_bench mesh_load_bench.cpp LIBS gspm_engine)
