# photon tests (issue 3)
gspm_test(photon_map_test photon_map_test.cpp LIBS gspm_photon)
gspm_test(photon_tracer_test photon_tracer_test.cpp LIBS gspm_photon)
gspm_test(pass_plan_test pass_plan_test.cpp LIBS gspm_photon)
gspm_test(photon_integrator_test photon_integrator_test.cpp LIBS gspm_photon)
gspm_test(photon_gather_radiance_test photon_gather_radiance_test.cpp LIBS gspm_photon)
gspm_test(chart_table_test chart_table_test.cpp LIBS gspm_photon)
gspm_test(ray_offset_test ray_offset_test.cpp LIBS gspm_photon)
# Samplers in the photon integrator: gather-rate weighting, MIS direct light, thread determinism.
gspm_test(sample_rate_test sample_rate_test.cpp LIBS gspm_photon)
gspm_test(contact_test contact_test.cpp LIBS gspm_photon)
# The photon integrator's settings, and every part's composed (the docs table).
gspm_test(photon_render_settings_test photon_render_settings_test.cpp LIBS gspm_photon)
gspm_test(render_settings_table_test render_settings_table_test.cpp LIBS gspm_photon)
