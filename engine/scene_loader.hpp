// Reads a gspm scene file (JSON, optionally referring to OBJ/MTL meshes) into
// a finalized Scene. Every problem in the input is an InputError naming the
// file, the JSON pointer and the line; nothing is silently defaulted.
//
// Scene file format (every number must be finite and a non-zero one must not
// underflow to 0; unknown keys and keys given twice in one object are
// errors; at most 64 levels of nesting; the file at most 256 MiB of text,
// an OBJ 1 GiB, an MTL 64 MiB: engine/input_file.hpp):
//
// {
//   "camera": {                              required ("/camera: missing camera")
//     "position": [x, y, z],                 required
//     "look_at":  [x, y, z],                 required, != position
//     "up":       [x, y, z],                 default [0, 1, 0], not parallel to the view
//     "fov":      39.3,                      vertical degrees in (0, 180), default 40
//     "resolution": [w, h]                   each 1..16384, default [512, 512]
//   (the ranges below are engine/setting_ranges.hpp's, which the flags share)
//   },
//   "render": {...}                          optional; the keys are those of the
//                                            descriptions the loader is given (every
//                                            part's: photon/render_settings_table.hpp);
//                                            each key, its range and default are in
//                                            docs/settings.md (the flags share them)
//   "materials": {                           optional; name -> material
//     "<name>": {"type": "diffuse",    "albedo": [r, g, b]}             albedo required
//             | {"type": "diffuse",    "texture": "wood.png", "albedo": [r, g, b] (default 1)}
//                 albedo = albedo * the texture at the point's uv, bilinear, repeated;
//                 integer images (PNG, JPEG) are sRGB-decoded, float ones (EXR) linear;
//                 file relative to the scene file's folder; texels must be in [0, 1]
//             | {"type": "emissive",   "radiance": [r, g, b], "albedo": [r, g, b] (default 0)}
//                 ("texture" as for diffuse, for the albedo; the radiance is constant)
//             | {"type": "mirror",     "albedo": [r, g, b] (default 1)}
//             | {"type": "dielectric", "ior": 1.5, "albedo": [r, g, b] (default 1)}
//     albedo components in [0, 1]; radiance components in [0, 1e15]
//     (setting_ranges.hpp: brighter overflows float); ior in [1, 4].
//   },
//   "shapes": [                              optional; each entry one of
//     {"type": "quad", "vertices": [p0, p1, p2, p3], "material": "<name>"}
//         two triangles p0-p1-p2 and p0-p2-p3; the face normal follows the
//         right-hand rule, normalize(cross(p1 - p0, p2 - p0)), and emission
//         leaves the front side only; optional "uvs": [[u, v] x 4], default
//         [[0, 0], [1, 0], [1, 1], [0, 1]] (uv (0, 0) is a texture's bottom-left),
//     {"type": "triangle", "vertices": [p0, p1, p2], "material": "<name>"},
//         optional "uvs": [[u, v] x 3] (none by default),
//     {"type": "box", "min": [..], "max": [..], "material": "<name>",
//      "normals": "out" | "in"}             12 triangles, default "out",
//     {"type": "mesh", "file": "mesh.obj", "material": "<name>"}
//         ("obj" is the older name of the same shape) the format by the
//         file's extension: .obj (mesh_loader.hpp), .ply (ply_loader.hpp),
//         .gltf or .glb (gltf_loader.hpp); file relative to the scene file's
//         folder (or absolute); the optional "material" overrides the file's,
//         without it every face needs a material from the file (usemtl, a
//         glTF material). File materials are named "<file>:<name>". Vertex
//         normals become shading normals (engine/surface.hpp).
//     Every shape may also carry "name" (default "<type><index>") and
//     "transform".
//   ],
//   "transform": {...}                       optional; applied after each shape's
//                                            own transform to every shape and to the
//                                            camera position, look_at (and up)
// }
//
// A transform is {"scale": s | [sx, sy, sz] (non-zero), "rotate_y": degrees,
// "translate": [x, y, z]}, all optional, applied in that order: scale, then
// rotate about +y (right-handed: +90 takes +x to -z), then translate. A
// mirroring scale (negative determinant) reverses triangle winding so face
// normals keep pointing out of the same side of each surface. Degenerate
// (zero-area) triangles are legal; NaN/Inf coordinates are not, nor
// coordinates that a transform pushes beyond float's range.
#pragma once

#include <functional>
#include <string>

#include "engine/scene.hpp"

namespace gspm {

// Checks of values whose grammar belongs to a library above the engine (the
// sample-set spec is gather's: gather/sample_set_factory.hpp). Each throws
// InputError on a bad value; the loader reports it at the value's file, JSON
// path and line, as any other key's error. Unset: the value is not checked here.
struct SceneChecks {
  std::function<void(const std::string& spec)> samples;  // "render": {"samples": ...}
};

// The text of the scene file at `path` (at most kMaxSceneFileBytes); throws
// InputError naming the file when it cannot be read.
std::string readSceneFile(const std::string& path);

// Reads the scene file at `path`; meshes are found relative to its folder.
// `settings` are the keys "render" may hold, each read and checked by its
// description; any other key is an error. The engine knows only its own
// (engineSettingDescriptions()); every part's are
// photon/render_settings_table.hpp's renderSettingDescriptions().
Scene loadScene(const std::string& path, const SettingDescriptions& settings,
                const SceneChecks& checks = {});

// Parses scene JSON text. `fileName` is used in messages and as
// scene.sourcePath; `baseDir` is where relative mesh paths start.
Scene parseScene(const std::string& jsonText, const std::string& fileName,
                 const std::string& baseDir, const SettingDescriptions& settings,
                 const SceneChecks& checks = {});

}  // namespace gspm
