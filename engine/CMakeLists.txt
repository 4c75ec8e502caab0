# engine: scene, Embree adapter, camera, film, materials, lights, the render
# loop and the reference path tracer. Knows nothing of photons or gathers.
add_library(gspm_engine
  assimp_mesh.cpp
  atomic_file.cpp
  bsdf.cpp
  camera.cpp
  direct_light.cpp
  embree_scene.cpp
  gltf_loader.cpp
  image_io.cpp
  input_file.cpp
  json_reader.cpp
  light_sampler.cpp
  material_table.cpp
  materials/dielectric.cpp
  materials/diffuse.cpp
  materials/emissive.cpp
  materials/mirror.cpp
  mesh_file.cpp
  mesh_loader.cpp
  path_tracer.cpp
  ply_loader.cpp
  quad_pairs.cpp
  progress.cpp
  render_settings.cpp
  renderer.cpp
  sampler.cpp
  scene.cpp
  scene_builder.cpp
  scene_loader.cpp
  setting_ranges.cpp
  stats.cpp
  texture.cpp
)
target_include_directories(gspm_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gspm_engine
  PUBLIC glm::glm nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE embree OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader assimp::assimp gspm_options)
