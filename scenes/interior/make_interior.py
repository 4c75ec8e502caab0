#!/usr/bin/env python3
"""Writes the example interior (docs/interior.md): a room with a window and
furniture, a textured wooden floor, a rug and a painting, a smooth vase (binary
PLY with normals) and a bowl (glTF .glb with normals and its own material).

    python3 scenes/interior/make_interior.py OUT_DIR
    gspm render OUT_DIR/interior.json

Procedural and deterministic, standard library only: nothing large is
committed, the same files come out every time.
"""
import json
import math
import os
import struct
import sys
import zlib


# ---- images: 8-bit sRGB PNG ---------------------------------------------------

def write_png(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b) in [0, 1], sRGB-encoded values; y = 0 is the top row."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter: none
        for x in range(width):
            rows.extend(max(0, min(255, round(255 * c))) for c in pixel(x, y))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(rows), 9)))
        f.write(chunk(b"IEND", b""))


def hash01(*ints):
    """A repeatable pseudo-random number in [0, 1) from integers."""
    h = 2166136261
    for i in ints:
        h = ((h ^ (i & 0xFFFFFFFF)) * 16777619) & 0xFFFFFFFF
    h ^= h >> 13
    h = (h * 0x5BD1E995) & 0xFFFFFFFF
    return (h ^ (h >> 15)) / 2**32


def wood(x, y, size=512, planks=8):
    """Planks along x, each its own shade, with grain lines and dark seams."""
    plank = y * planks // size
    v = (y * planks % size) / size
    offset = hash01(plank, 7) * size
    board = int((x + offset) // (size / 2))  # two boards a plank length
    shade = 0.75 + 0.25 * hash01(plank, board)
    grain = 0.06 * math.sin(40 * v + 6 * math.sin((x + offset) / 37.0) + plank)
    seam = 0.55 if v < 0.03 or (x + offset) % (size / 2) < 2 else 1.0
    base = (0.55, 0.36, 0.20)
    return tuple(min(1.0, c * (shade + grain) * seam) for c in base)


def rug(x, y, size=256):
    """Concentric bands and a border: a rug's pattern."""
    d = max(abs(x - size / 2), abs(y - size / 2)) / (size / 2)
    band = int(d * 6)
    colours = [(0.62, 0.12, 0.10), (0.85, 0.70, 0.45), (0.15, 0.20, 0.40),
               (0.62, 0.12, 0.10), (0.85, 0.70, 0.45), (0.30, 0.10, 0.08)]
    return colours[min(band, 5)]


def painting(x, y, w=256, h=192):
    """A landscape: sky, sun, hills, a lake; its top-left corner is sky."""
    u, v = x / w, y / h
    if (u - 0.75) ** 2 + (v - 0.25) ** 2 < 0.006:
        return (0.98, 0.85, 0.40)
    hill = 0.55 + 0.08 * math.sin(9 * u) + 0.05 * math.sin(23 * u + 1)
    if v < hill:
        return (0.45 + 0.3 * v, 0.62 + 0.25 * v, 0.90)
    if v < 0.8:
        return (0.20, 0.45 - 0.2 * (v - hill), 0.18)
    return (0.15, 0.30, 0.50)


# ---- meshes ---------------------------------------------------------------------

def lathe(profile, segments):
    """Surface of revolution about +y of (radius, height) points, bottom to top,
    with smooth normals from the profile's slope: (positions, normals, faces)."""
    pos, nrm, faces = [], [], []
    for i, (r, y) in enumerate(profile):
        a = profile[max(i - 1, 0)]
        b = profile[min(i + 1, len(profile) - 1)]
        dr, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dr, dy) or 1.0
        nr, ny = dy / length, -dr / length  # outward normal of the profile
        for j in range(segments):
            phi = 2 * math.pi * j / segments
            c, s = math.cos(phi), math.sin(phi)
            pos.append((r * c, y, r * s))
            nrm.append((nr * c, ny, nr * s))
    for i in range(len(profile) - 1):
        for j in range(segments):
            a = i * segments + j
            b = i * segments + (j + 1) % segments
            faces.append((a, a + segments, b))
            faces.append((b, a + segments, b + segments))
    return pos, nrm, faces


def vase_profile(n=160):
    out = []
    for i in range(n + 1):
        t = i / n
        r = 0.09 + 0.07 * math.sin(math.pi * t * 1.2) + 0.03 * math.sin(5 * math.pi * t)
        out.append((max(r, 0.04), 0.45 * t))
    return out


def bowl_profile(n=48):
    # Outside from the foot up to the rim, then the inside back down.
    out = []
    for i in range(n + 1):
        a = math.pi / 2 * i / n
        out.append((0.02 + 0.16 * math.sin(a), 0.1 * (1 - math.cos(a))))
    for i in range(n, -1, -1):
        a = math.pi / 2 * i / n
        out.append((0.01 + 0.15 * math.sin(a), 0.012 + 0.09 * (1 - math.cos(a))))
    return out


def write_ply(path, pos, nrm, faces):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
                 "property float x\nproperty float y\nproperty float z\n"
                 "property float nx\nproperty float ny\nproperty float nz\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(pos), len(faces))).encode())
        for p, n in zip(pos, nrm):
            f.write(struct.pack("<6f", *p, *n))
        for t in faces:
            f.write(struct.pack("<B3i", 3, *t))


def write_glb(path, pos, nrm, faces, material):
    binary = b"".join(struct.pack("<3f", *p) for p in pos)
    normals_at = len(binary)
    binary += b"".join(struct.pack("<3f", *n) for n in nrm)
    indices_at = len(binary)
    binary += b"".join(struct.pack("<3I", *t) for t in faces)
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "gspm scenes/interior/make_interior.py"},
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": normals_at},
                        {"buffer": 0, "byteOffset": normals_at, "byteLength": indices_at - normals_at},
                        {"buffer": 0, "byteOffset": indices_at, "byteLength": len(binary) - indices_at}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
                       "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5125, "count": 3 * len(faces), "type": "SCALAR"}],
        "materials": [material],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary)))
        f.write(struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", len(binary), b"BIN\0") + binary)


# ---- the room -------------------------------------------------------------------

W, H, D = 5.0, 2.8, 4.0  # x, y, z: floor at y = 0, the window in the wall z = 0


def quad(p0, p1, p2, p3, material, name, uvs=None):
    q = {"type": "quad", "name": name, "vertices": [p0, p1, p2, p3], "material": material}
    if uvs:
        q["uvs"] = uvs
    return q


def box(lo, hi, material, name):
    return {"type": "box", "name": name, "min": lo, "max": hi, "material": material}


def legs(x, z, dxs, dzs, side, height, material, name, shapes):
    """Square legs of the given side from the floor up to height, at (x + dx, z + dz)."""
    for dx in dxs:
        for dz in dzs:
            shapes.append(box([x + dx, 0, z + dz], [x + dx + side, height, z + dz + side],
                              material, name))


def table(x, z, shapes):
    top = 0.75
    shapes.append(box([x - 0.7, top - 0.04, z - 0.45], [x + 0.7, top, z + 0.45], "oak", "table-top"))
    legs(x, z, (-0.62, 0.58), (-0.38, 0.34), 0.04, top - 0.04, "oak", "table-leg", shapes)


def chair(x, z, facing, shapes):
    """facing: +1 looks toward +z, -1 toward -z."""
    seat = 0.45
    shapes.append(box([x - 0.22, seat - 0.04, z - 0.22], [x + 0.22, seat, z + 0.22], "painted", "chair-seat"))
    legs(x, z, (-0.2, 0.17), (-0.2, 0.17), 0.03, seat - 0.04, "painted", "chair-leg", shapes)
    back_z = z - 0.22 * facing
    shapes.append(box([x - 0.22, seat, min(back_z, back_z + 0.03 * facing)],
                      [x + 0.22, seat + 0.45, max(back_z, back_z + 0.03 * facing)], "painted", "chair-back"))


def bookshelf(x0, shapes):
    """Against the back wall z = D, from x0, 1.2 wide, 2 high, 0.3 deep, with books."""
    z1, z0 = D, D - 0.3
    for s in range(5):
        y = 0.02 + s * 0.48
        shapes.append(box([x0, y, z0], [x0 + 1.2, y + 0.03, z1], "oak", "shelf"))
    for sx in (x0, x0 + 1.17):
        shapes.append(box([sx, 0, z0], [sx + 0.03, 2.0, z1], "oak", "shelf-side"))
    for s in range(4):
        y = 0.05 + s * 0.48
        x = x0 + 0.05
        k = 0
        while x < x0 + 1.1:
            w = 0.025 + 0.03 * hash01(s, k)
            h = 0.25 + 0.15 * hash01(k, s, 3)
            shapes.append(box([x, y, z0 + 0.04], [min(x + w, x0 + 1.14), y + h, z1 - 0.03],
                              "book%d" % (k % 3), "book"))
            x += w + 0.004
            k += 1


def sofa(shapes):
    x0, x1, z0, z1 = 3.2, 4.9, 1.2, 2.1  # along the right wall
    shapes.append(box([x0, 0.1, z0], [x1, 0.45, z1], "fabric", "sofa-base"))
    shapes.append(box([x1 - 0.2, 0.45, z0], [x1, 0.85, z1], "fabric", "sofa-back"))
    for z in (z0, z1 - 0.18):
        shapes.append(box([x0, 0.45, z], [x1 - 0.2, 0.62, z + 0.18], "fabric", "sofa-arm"))
    for x in (x0 + 0.05, x1 - 0.1):
        for z in (z0 + 0.05, z1 - 0.1):
            shapes.append(box([x, 0, z], [x + 0.05, 0.1, z + 0.05], "oak", "sofa-foot"))


def scene():
    # Window: an opening in the wall z = 0, x 1.2..2.8, y 0.9..2.2, a sky
    # emitter outside facing in, and a ceiling light (a thin panel).
    wx0, wx1, wy0, wy1 = 1.2, 2.8, 0.9, 2.2
    shapes = [
        quad([0, 0, D], [W, 0, D], [W, 0, 0], [0, 0, 0], "floor", "floor",
             uvs=[[0, 0], [W / 1.25, 0], [W / 1.25, D / 1.25], [0, D / 1.25]]),
        quad([0, H, 0], [W, H, 0], [W, H, D], [0, H, D], "plaster", "ceiling"),
        quad([0, 0, D], [0, H, D], [W, H, D], [W, 0, D], "plaster", "back-wall"),
        quad([0, 0, 0], [0, H, 0], [0, H, D], [0, 0, D], "plaster", "left-wall"),
        quad([W, 0, D], [W, H, D], [W, H, 0], [W, 0, 0], "plaster", "right-wall"),
        # the window wall around its opening (normals into the room, +z)
        quad([0, 0, 0], [W, 0, 0], [W, wy0, 0], [0, wy0, 0], "plaster", "window-wall-below"),
        quad([0, wy1, 0], [W, wy1, 0], [W, H, 0], [0, H, 0], "plaster", "window-wall-above"),
        quad([0, wy0, 0], [wx0, wy0, 0], [wx0, wy1, 0], [0, wy1, 0], "plaster", "window-wall-left"),
        quad([wx1, wy0, 0], [W, wy0, 0], [W, wy1, 0], [wx1, wy1, 0], "plaster", "window-wall-right"),
        # the sky, 0.3 outside the opening, facing in
        quad([wx0 - 0.3, wy0 - 0.3, -0.3], [wx1 + 0.3, wy0 - 0.3, -0.3], [wx1 + 0.3, wy1 + 0.3, -0.3],
             [wx0 - 0.3, wy1 + 0.3, -0.3], "sky", "sky"),
        # ceiling panel, just below the ceiling, facing down
        quad([2.0, H - 0.01, 1.6], [3.0, H - 0.01, 1.6], [3.0, H - 0.01, 2.6], [2.0, H - 0.01, 2.6],
             "panel", "ceiling-light"),
        # rug and painting: textured quads
        quad([0.9, 0.005, 3.1], [3.1, 0.005, 3.1], [3.1, 0.005, 1.0], [0.9, 0.005, 1.0], "rug", "rug"),
        # seen from the room (+x) its left edge is at z = 2.4: uv (0, 0) there, at the bottom
        quad([0.01, 1.2, 2.4], [0.01, 1.2, 1.2], [0.01, 2.1, 1.2], [0.01, 2.1, 2.4], "painting", "painting"),
        {"type": "mesh", "name": "vase", "file": "vase.ply", "material": "glaze",
         "transform": {"translate": [2.25, 0.75, 1.95]}},
        {"type": "mesh", "name": "bowl", "file": "bowl.glb",
         "transform": {"translate": [1.55, 0.75, 2.25]}},
    ]
    table(2.0, 2.05, shapes)
    chair(2.0, 1.25, +1, shapes)
    chair(2.0, 2.85, -1, shapes)
    bookshelf(0.3, shapes)
    sofa(shapes)
    return {
        "camera": {"position": [4.3, 1.6, 0.4], "look_at": [1.6, 0.9, 2.7], "fov": 60,
                   "resolution": [640, 480]},
        "render": {"integrator": "photon", "spp": 16, "photons": 400000, "caustic_photons": 0,
                   "samples": "geodesic:145"},
        "materials": {
            "floor": {"type": "diffuse", "texture": "wood.png"},
            "rug": {"type": "diffuse", "texture": "rug.png"},
            "painting": {"type": "diffuse", "texture": "painting.png"},
            "plaster": {"type": "diffuse", "albedo": [0.78, 0.76, 0.72]},
            "oak": {"type": "diffuse", "albedo": [0.45, 0.30, 0.17]},
            "painted": {"type": "diffuse", "albedo": [0.20, 0.32, 0.28]},
            "fabric": {"type": "diffuse", "albedo": [0.35, 0.38, 0.55]},
            "glaze": {"type": "diffuse", "albedo": [0.70, 0.55, 0.35]},
            "book0": {"type": "diffuse", "albedo": [0.55, 0.12, 0.10]},
            "book1": {"type": "diffuse", "albedo": [0.12, 0.25, 0.45]},
            "book2": {"type": "diffuse", "albedo": [0.75, 0.68, 0.50]},
            "sky": {"type": "emissive", "radiance": [6.0, 7.0, 9.0]},
            "panel": {"type": "emissive", "radiance": [9.0, 8.0, 6.5]},
        },
        "shapes": shapes,
    }


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_interior.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "wood.png"), 512, 512, wood)
    write_png(os.path.join(out, "rug.png"), 256, 256, rug)
    write_png(os.path.join(out, "painting.png"), 256, 192, painting)
    write_ply(os.path.join(out, "vase.ply"), *lathe(vase_profile(), 128))
    write_glb(os.path.join(out, "bowl.glb"), *lathe(bowl_profile(), 96),
              {"name": "ceramic", "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.85, 0.8, 1],
                                                           "metallicFactor": 0}})
    with open(os.path.join(out, "interior.json"), "w") as f:
        json.dump(scene(), f, indent=1)
        f.write("\n")
    print("wrote", os.path.join(out, "interior.json"))


if __name__ == "__main__":
    main()
