# gather tests (issues 4, 5): sample sets (the paper's four kinds), Lambert's formula, clipping, the two
# gathers against each other and against analytic irradiance.
# The tests that load scenes/cornell-box.json (tests/gather/test_scenes.hpp) link
# gspm_photon for its photon keys (photon/render_settings_table.hpp).
gspm_test(sample_set_test sample_set_test.cpp LIBS gspm_gather)
gspm_test(lambert_test lambert_test.cpp LIBS gspm_gather)
gspm_test(sample_window_clip_test sample_window_clip_test.cpp LIBS gspm_gather)
gspm_test(gather_test gather_test.cpp LIBS gspm_gather gspm_photon)
gspm_test(irradiance_test irradiance_test.cpp LIBS gspm_gather gspm_photon)
gspm_test(sample_sets_paper_test sample_sets_paper_test.cpp LIBS gspm_gather gspm_photon)
gspm_test(unordered_sets_test unordered_sets_test.cpp LIBS gspm_gather gspm_photon)
gspm_test(coincident_faces_test coincident_faces_test.cpp LIBS gspm_gather)
gspm_test(culling_test culling_test.cpp LIBS gspm_gather gspm_verify)
gspm_test(convex_solids_test convex_solids_test.cpp LIBS gspm_gather)
gspm_test(gather_settings_test gather_settings_test.cpp LIBS gspm_gather)
gspm_test(isa_test isa_test.cpp LIBS gspm_gather gspm_verify)
# The baseline kernels (gather/cpu_isa.hpp) forced, as on a CPU without
# AVX2: the gather tests again, each as x86-64/<name>.
foreach(t gather_test culling_test convex_solids_test irradiance_test isa_test unordered_sets_test coincident_faces_test)
  gtest_discover_tests(${t} TEST_PREFIX "x86-64/" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 ENVIRONMENT "GSPM_ISA=x86-64")
endforeach()
# No AVX outside the x86-64-v3 kernels of the gspm binary.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME Isa.NoAvxOutsideTheV3Kernels
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-isa-symbols $<TARGET_FILE:gspm>)
endif()
