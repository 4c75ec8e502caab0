# verify tests (issue 6): the stability suite's Must-show properties per case,
# and the bad-input scenes through the gspm binary.
gspm_test(stability_suite_test stability_suite_test.cpp LIBS gspm_verify)
gspm_test(stability_cli_test stability_cli_test.cpp LIBS gspm_engine)
add_dependencies(stability_cli_test gspm)
# The paper's tables (issue 5): Lambert's irradiance on the Figure 6 scene
# against numerical integration, small runs of both tables.
gspm_test(paper_tables_test paper_tables_test.cpp LIBS gspm_verify)
# The generated scale scenes of `gspm bench gather` (their counts, their files).
gspm_test(scale_scenes_test scale_scenes_test.cpp LIBS gspm_verify)
# The error metrics of `gspm diff` and `render --reference` (issue 13), the
# emitter mask on the Cornell box, the false-colour difference image.
gspm_test(image_metrics_test image_metrics_test.cpp LIBS gspm_verify)
gspm_test(emitter_mask_test emitter_mask_test.cpp LIBS gspm_verify)
gspm_test(difference_image_test difference_image_test.cpp LIBS gspm_verify OpenImageIO::OpenImageIO)
# gspm sweep's rows, Pareto front, recommendation and files on hand-made rows (issue 13).
gspm_test(sweep_report_test sweep_report_test.cpp LIBS gspm_verify)
# The reference cache (issue 13): keys, cache hits, corrupt files, the cache folder.
gspm_test(reference_cache_test reference_cache_test.cpp LIBS gspm_verify OpenImageIO::OpenImageIO)
