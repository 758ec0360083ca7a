#!/usr/bin/env python3
"""Writes the small sample meshes used by tests/unit/mesh_io_*_test.cc.

Run from this folder: python3 make_samples.py. The files are committed; rerun only to change
them. Geometry: the wetted surface of a box barge, x in [-2, 2], y in [-1, 1], z in [-1, 0]
(volume 8 m^3), open along the waterline z = 0, normals out of the body into the fluid.
Half meshes (GDF, Nemoh) hold y >= 0 with ISY = 1; the bow end is two triangles (a repeated
vertex). STL holds the full surface as 10 triangles.
"""
import struct


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def oriented(corners, outward):
    """Returns the corners ordered so that the right-hand normal points along `outward`."""
    if len(corners) == 3:
        n = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]))
    else:
        n = cross(sub(corners[2], corners[0]), sub(corners[3], corners[1]))
    return corners if dot(n, outward) > 0 else corners[::-1]


def half_panels():
    panels = []
    for x0, x1 in ((-2, 0), (0, 2)):
        panels.append(oriented([[x0, 0, -1], [x1, 0, -1], [x1, 1, -1], [x0, 1, -1]], [0, 0, -1]))
        panels.append(oriented([[x0, 1, -1], [x1, 1, -1], [x1, 1, 0], [x0, 1, 0]], [0, 1, 0]))
    panels.append(oriented([[2, 0, -1], [2, 1, -1], [2, 1, 0]], [1, 0, 0]))
    panels.append(oriented([[2, 0, -1], [2, 1, 0], [2, 0, 0]], [1, 0, 0]))
    panels.append(oriented([[-2, 0, -1], [-2, 1, -1], [-2, 1, 0], [-2, 0, 0]], [-1, 0, 0]))
    return panels


def full_triangles():
    faces = [  # (corners of a rectangle in order around it, outward normal)
        ([[-2, -1, -1], [2, -1, -1], [2, 1, -1], [-2, 1, -1]], [0, 0, -1]),
        ([[-2, 1, -1], [2, 1, -1], [2, 1, 0], [-2, 1, 0]], [0, 1, 0]),
        ([[-2, -1, -1], [2, -1, -1], [2, -1, 0], [-2, -1, 0]], [0, -1, 0]),
        ([[2, -1, -1], [2, 1, -1], [2, 1, 0], [2, -1, 0]], [1, 0, 0]),
        ([[-2, -1, -1], [-2, 1, -1], [-2, 1, 0], [-2, -1, 0]], [-1, 0, 0]),
    ]
    triangles = []
    for c, n in faces:
        triangles.append(oriented([c[0], c[1], c[2]], n))
        triangles.append(oriented([c[0], c[2], c[3]], n))
    return triangles


def num(v):
    return repr(float(v))


def gdf(panels, per_line, npan=None, isy="1", header="box barge half, y >= 0"):
    lines = [header, "1.0 9.80665   ULEN GRAV", f"0 {isy}   ISX ISY",
             f"{len(panels) if npan is None else npan}"]
    for p in panels:
        corners = p if len(p) == 4 else p + [p[-1]]
        values = [num(c) for v in corners for c in v]
        for i in range(0, 12, per_line):
            lines.append(" ".join(values[i:i + per_line]))
    return "\n".join(lines) + "\n"


def nemoh(panels, isym=1):
    nodes, index, rows = [], {}, []
    for p in panels:
        ids = []
        for v in p:
            key = tuple(v)
            if key not in index:
                nodes.append(v)
                index[key] = len(nodes)
            ids.append(index[key])
        if len(ids) == 3:
            ids.append(ids[-1])
        rows.append(ids)
    out = [f"2 {isym}"]
    out += [f"{i + 1} {num(v[0])} {num(v[1])} {num(v[2])}" for i, v in enumerate(nodes)]
    out.append("0 0. 0. 0.")
    out += [" ".join(str(i) for i in r) for r in rows]
    out.append("0 0 0 0")
    return "\n".join(out) + "\n"


def stl_ascii(triangles):
    out = ["solid box_barge"]
    for t in triangles:
        out.append("  facet normal 0 0 0")  # deliberately wrong: the reader ignores it
        out.append("    outer loop")
        out += [f"      vertex {num(v[0])} {num(v[1])} {num(v[2])}" for v in t]
        out.append("    endloop")
        out.append("  endfacet")
    out.append("endsolid box_barge")
    return "\n".join(out) + "\n"


def stl_binary(triangles, header=b"solid binary box barge (header starts with solid on purpose)"):
    data = header.ljust(80, b" ")[:80] + struct.pack("<I", len(triangles))
    for t in triangles:
        data += struct.pack("<3f", 0, 0, 0)
        for v in t:
            data += struct.pack("<3f", *v)
        data += struct.pack("<H", 0)
    return data


def write(name, content):
    mode = "wb" if isinstance(content, bytes) else "w"
    with open(name, mode) as f:
        f.write(content)


def main():
    half = half_panels()
    tris = full_triangles()
    write("box_half.gdf", gdf(half, 12))
    write("box_half_3perline.gdf", gdf(half, 3))
    write("box_half.dat", nemoh(half))
    write("box_full_ascii.stl", stl_ascii(tris))
    write("box_full_binary.stl", stl_binary(tris))
    # Malformed files; each test checks the file:line and the problem named in the message.
    write("bad_truncated.gdf", gdf(half, 12, npan=12))  # declares 12, holds 7
    good = gdf(half, 12).split("\n")
    good[6] = good[6].replace("1.0", "abc", 1)  # panel 3 (line 7)
    write("bad_number.gdf", "\n".join(good))
    write("bad_isy.gdf", gdf(half, 12, isy="2"))
    good = gdf(half, 3).split("\n")
    good[9] = "nan 0.0 -1.0"  # panel 2, vertex 2 (line 10)
    write("bad_nonfinite.gdf", "\n".join(good))
    lines = nemoh(half).split("\n")
    panel_start = lines.index("0 0. 0. 0.") + 1
    lines[panel_start + 1] = "1 2 99 4"  # panel 2
    write("bad_index.dat", "\n".join(lines))
    write("bad_no_terminator.dat", "\n".join(nemoh(half).split("\n")[:-2]) + "\n")
    write("bad_truncated_binary.stl", stl_binary(tris, header=b"binary box barge")[:84 + 50 * 6 + 20])
    text = stl_ascii(tris).split("\n")
    text[10] = text[10].replace("vertex", "vertx")  # facet 2, line 11
    write("bad_keyword.stl", "\n".join(text))


if __name__ == "__main__":
    main()
