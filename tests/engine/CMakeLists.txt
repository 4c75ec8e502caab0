# engine tests

# The tests that load a scene with every part's render keys (scenes/*.json)
# link gspm_photon for the composed list (photon/render_settings_table.hpp).
# Scene file loader, OBJ/MTL loader, checked JSON reader and scenes/cornell-box.json.
gspm_test(scene_loader_test scene_loader_test.cpp LIBS gspm_photon)
gspm_test(embree_scene_test embree_scene_test.cpp LIBS gspm_engine)
gspm_test(path_tracer_test path_tracer_test.cpp LIBS gspm_engine)
gspm_test(image_io_test image_io_test.cpp LIBS gspm_engine)
# The one quad detector the gather and the lookup share.
gspm_test(quad_pairs_test quad_pairs_test.cpp LIBS gspm_photon)
gspm_test(scene_frame_test scene_frame_test.cpp LIBS gspm_engine)
gspm_test(setting_ranges_test setting_ranges_test.cpp LIBS gspm_photon)
gspm_test(render_settings_test render_settings_test.cpp LIBS gspm_engine)
gspm_test(material_test material_test.cpp LIBS gspm_engine)
# PLY and glTF against OBJ, glTF nodes and materials, bad mesh files.
gspm_test(mesh_formats_test mesh_formats_test.cpp LIBS gspm_engine)
# Shading normals: interpolation, transforms, and the guards against light leaks.
gspm_test(shading_normal_test shading_normal_test.cpp LIBS gspm_engine)
# Textured albedo: lookup, sRGB, JSON/MTL/glTF textures, furnaces (the photon one needs gspm_photon).
gspm_test(texture_test texture_test.cpp LIBS gspm_photon OpenImageIO::OpenImageIO)
# The example interior's script and the scene it writes.
gspm_test(interior_scene_test interior_scene_test.cpp LIBS gspm_photon)
# The fuzz targets' seeds and findings (tests/fuzz/), replayed.
gspm_test(fuzz_regression_test fuzz_regression_test.cpp LIBS gspm_photon)
# Camera-path samplers: stratification, determinism, the gather-rate weights.
gspm_test(sampler_test sampler_test.cpp LIBS gspm_engine)
