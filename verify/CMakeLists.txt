# verify: checks that compare gspm's methods with each other and with
# analytic answers -- the numerical stability suite behind `gspm stability`
# and the paper's tables behind `gspm tables` -- and the generated scale
# scenes and the timing loop behind `gspm bench gather`; the error metrics,
# emitter mask and difference image behind `gspm diff` and `render --reference`;
# the cache of path-traced references behind `gspm reference`.
add_library(gspm_verify
  difference_image.cpp
  emitter_mask.cpp
  gather_bench.cpp
  image_inputs.cpp
  image_metrics.cpp
  paper_tables.cpp
  reference_cache.cpp
  scale_scenes.cpp
  stability_cases.cpp
  stability_suite.cpp
  sweep_report.cpp
)
target_link_libraries(gspm_verify
  PUBLIC gspm_engine gspm_gather gspm_photon
  PRIVATE OpenImageIO::OpenImageIO gspm_options)
# The repository's scenes/, where the cases find cornell-box.json and extreme/.
target_compile_definitions(gspm_verify PRIVATE GSPM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
