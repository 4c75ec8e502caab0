# libFuzzer + ASan + UBSan targets for the scene reader and the OBJ/MTL
# reader. A project of its own, built with Clang by tests/fuzz/run, never by
# the default build: it compiles only the loader's sources (gather/ does not
# build with Clang) and tinyobjloader's implementation, so the fuzzer sees and
# instruments the OBJ parser too.
cmake_minimum_required(VERSION 3.25)
project(gspm_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(GSPM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(${GSPM_ROOT}/cmake/OpenImageIO.cmake)  # textures named by a scene
find_package(assimp 5 REQUIRED)                # mesh files other than OBJ

set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_library(gspm_loader OBJECT
  ${GSPM_ROOT}/engine/assimp_mesh.cpp
  ${GSPM_ROOT}/engine/atomic_file.cpp
  ${GSPM_ROOT}/engine/bsdf.cpp
  ${GSPM_ROOT}/engine/gltf_loader.cpp
  ${GSPM_ROOT}/engine/image_io.cpp
  ${GSPM_ROOT}/engine/input_file.cpp
  ${GSPM_ROOT}/engine/json_reader.cpp
  ${GSPM_ROOT}/engine/material_table.cpp
  ${GSPM_ROOT}/engine/materials/dielectric.cpp
  ${GSPM_ROOT}/engine/materials/diffuse.cpp
  ${GSPM_ROOT}/engine/materials/emissive.cpp
  ${GSPM_ROOT}/engine/materials/mirror.cpp
  ${GSPM_ROOT}/engine/mesh_file.cpp
  ${GSPM_ROOT}/engine/mesh_loader.cpp
  ${GSPM_ROOT}/engine/ply_loader.cpp
  ${GSPM_ROOT}/engine/quad_pairs.cpp
  ${GSPM_ROOT}/engine/render_settings.cpp
  ${GSPM_ROOT}/engine/scene.cpp
  ${GSPM_ROOT}/engine/scene_loader.cpp
  ${GSPM_ROOT}/engine/setting_ranges.cpp
  ${GSPM_ROOT}/engine/texture.cpp
  # Every part's render keys (the seeds set them): these three need only the engine.
  ${GSPM_ROOT}/gather/gather_settings.cpp
  ${GSPM_ROOT}/photon/photon_render_settings.cpp
  ${GSPM_ROOT}/photon/render_settings_table.cpp
  tinyobj_implementation.cpp)
target_include_directories(gspm_loader PUBLIC ${GSPM_ROOT})
# The Debian package is built with doubles; the loader expects them.
target_compile_definitions(gspm_loader PUBLIC TINYOBJLOADER_USE_DOUBLE)
target_link_libraries(gspm_loader PUBLIC glm::glm nlohmann_json::nlohmann_json
                      OpenImageIO::OpenImageIO assimp::assimp)
# The library is instrumented for coverage without libFuzzer's main.
target_compile_options(gspm_loader PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

foreach(target scene_fuzzer obj_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gspm_loader)
  target_compile_options(${target} PRIVATE ${sanitize})
  target_link_options(${target} PRIVATE ${sanitize})
  target_compile_definitions(${target} PRIVATE GSPM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
