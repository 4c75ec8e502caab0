#!/usr/bin/env python3
"""8x8-pixel blocks of scenes/contact.json's box front face along its base
(docs/quality.md, "No leaks at contacts"): the relative error of each block's
mean luminance, image against reference, both EXR read through
`oiiotool --dumpdata`. Blocks are aligned to the base (the lowest block of each
8-pixel column has the face's last row as its bottom row); row 0 touches the
base, negative rows are the floor in front of it.

    python3 scenes/contact_blocks.py scenes/contact.json A.exr ref.exr [out.json]
"""
import json, math, re, subprocess, sys

def load(path):
    out = subprocess.run(['oiiotool', '--dumpdata', path], check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    m = re.search(r'(\d+) x\s+(\d+)', lines[0]); w, h = int(m.group(1)), int(m.group(2))
    img = [[0.0] * w for _ in range(h)]
    for line in lines[1:]:
        m = re.match(r'\s*Pixel \((\d+), (\d+)\): (\S+) (\S+) (\S+)', line)
        if not m: continue
        x, y = int(m.group(1)), int(m.group(2))
        r, g, b = float(m.group(3)), float(m.group(4)), float(m.group(5))
        img[y][x] = 0.2126 * r + 0.7152 * g + 0.0722 * b
    return img, w, h

def norm(v):
    l = math.sqrt(sum(c * c for c in v)); return [c / l for c in v]
def cross(a, b):
    return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]

def face_mask(scene, w, h):
    cam = scene['camera']
    pos, look, up = cam['position'], cam['look_at'], cam['up']
    fwd = norm([look[i] - pos[i] for i in range(3)])
    right = norm(cross(fwd, up)); upv = cross(right, fwd)
    t = math.tan(0.5 * cam['fov'] * math.pi / 180); aspect = w / h
    face = [v for v in scene['shapes'] if v['name'] == 'box-front'][0]['vertices']
    xs = [v[0] for v in face]; ys = [v[1] for v in face]; z = face[0][2]
    mask = [[None] * w for _ in range(h)]
    for py in range(h):
        for px in range(w):
            sx = (2 * (px + 0.5) / w - 1) * t * aspect
            sy = (1 - 2 * (py + 0.5) / h) * t
            d = [fwd[i] + sx * right[i] + sy * upv[i] for i in range(3)]
            s = (z - pos[2]) / d[2]
            X, Y = pos[0] + s * d[0], pos[1] + s * d[1]
            if min(xs) < X < max(xs) and min(ys) < Y < max(ys):
                mask[py][px] = Y  # height above the floor
    return mask

def main():
    scene = json.load(open(sys.argv[1]))
    img, w, h = load(sys.argv[2])
    ref, w2, h2 = load(sys.argv[3])
    assert (w, h) == (w2, h2)
    mask = face_mask(scene, w, h)
    B = 8
    rows = {}  # block row above the base (0 = touching it) -> list of rel errors
    for bx in range(0, w - B + 1, B):
        # blocks aligned to the base: the lowest has the face's last row of
        # this column as its bottom row
        cols = range(bx, bx + B)
        face_rows = [y for y in range(h) if all(mask[y][x] is not None for x in cols)]
        if not face_rows: continue
        L = face_rows[-1]
        blocks = []
        by = L - B + 1
        while by >= 0 and all(mask[y][x] is not None for y in range(by, by + B) for x in cols):
            blocks.append(by); by -= B
        below = []  # floor blocks in front of the base: rows under the face's last row
        by = L + 1
        while by + B <= h:
            below.append(by); by += B
        for k, by in enumerate(below):
            a = sum(img[y][x] for y in range(by, by + B) for x in cols) / B / B
            r = sum(ref[y][x] for y in range(by, by + B) for x in cols) / B / B
            rows.setdefault(-1 - k, []).append((a - r) / r)
        for k, by in enumerate(blocks):
            a = sum(img[y][x] for y in range(by, by + B) for x in range(bx, bx + B)) / B / B
            r = sum(ref[y][x] for y in range(by, by + B) for x in range(bx, bx + B)) / B / B
            rows.setdefault(k, []).append((a - r) / r)
    out = {}
    for k in sorted(rows):
        e = rows[k]
        out[k] = {'blocks': len(e), 'mean_signed': sum(e) / len(e),
                  'mean_abs': sum(abs(v) for v in e) / len(e), 'max': max(e), 'min': min(e)}
    for k, v in out.items():
        print('block row %d above the base (negative: the floor in front): %2d blocks, mean %+.3f, mean |.| %.3f, range [%+.3f, %+.3f]'
              % (k, v['blocks'], v['mean_signed'], v['mean_abs'], v['min'], v['max']))
    if len(sys.argv) > 4: json.dump(out, open(sys.argv[4], 'w'), indent=1)

main()
