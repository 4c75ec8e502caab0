# engine tests

# Scene file loader, OBJ/MTL loader, checked JSON reader and scenes/cornell-box.json.
gspm_test(scene_loader_test scene_loader_test.cpp LIBS gspm_engine)
gspm_test(embree_scene_test embree_scene_test.cpp LIBS gspm_engine)
gspm_test(path_tracer_test path_tracer_test.cpp LIBS gspm_engine)
gspm_test(image_io_test image_io_test.cpp LIBS gspm_engine)
gspm_test(scene_frame_test scene_frame_test.cpp LIBS gspm_engine)
gspm_test(setting_ranges_test setting_ranges_test.cpp LIBS gspm_engine)
# The fuzz targets' seeds and findings (tests/fuzz/), replayed.
gspm_test(fuzz_regression_test fuzz_regression_test.cpp LIBS gspm_engine)
