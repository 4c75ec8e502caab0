# gather tests (issues 4, 5): sample sets (the paper's four kinds), Lambert's formula, clipping, the two
# gathers against each other and against analytic irradiance.
gspm_test(sample_set_test sample_set_test.cpp LIBS gspm_gather)
gspm_test(lambert_test lambert_test.cpp LIBS gspm_gather)
gspm_test(sample_window_clip_test sample_window_clip_test.cpp LIBS gspm_gather)
gspm_test(gather_test gather_test.cpp LIBS gspm_gather)
gspm_test(irradiance_test irradiance_test.cpp LIBS gspm_gather)
gspm_test(sample_sets_paper_test sample_sets_paper_test.cpp LIBS gspm_gather)
gspm_test(unordered_sets_test unordered_sets_test.cpp LIBS gspm_gather)
gspm_test(culling_test culling_test.cpp LIBS gspm_gather gspm_verify)
