#!/usr/bin/env python3
"""Seed corpora for the fuzz targets, from the project's examples and ../shared/data:
   make_seeds.py OUT_DIR [DATA_DIR]
Each seed is what its target reads (FuzzMeshReader and FuzzSceneDocument take a first
byte that picks the format or the kind of document)."""
import glob
import os
import struct
import sys

out = sys.argv[1]
root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
data = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "..", "shared", "data")
LIMIT = 200 * 1024  # bytes: small seeds mutate faster


def put(target, name, payload):
    folder = os.path.join(out, target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(payload)


def small(paths):
    return [p for p in paths if os.path.isfile(p) and os.path.getsize(p) <= LIMIT]


formats = ["ply", "stl", "obj", "vtp", "gltf", "glb"]
meshes = small(glob.glob(os.path.join(data, "*", "*.*")) + glob.glob(os.path.join(root, "Examples", "Data", "*.*")))
for p in meshes:
    ext = p.rsplit(".", 1)[-1].lower()
    if ext in formats:
        put("FuzzMeshReader", os.path.basename(p), bytes([formats.index(ext)]) + open(p, "rb").read())
    if ext in ("gltf", "glb"):
        put("FuzzGLTFScene", os.path.basename(p), open(p, "rb").read())
# Tiny meshes of every format, written here.
tet = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n" \
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n" + \
      "".join("%g %g %g\n" % v for v in tet) + "".join("3 %d %d %d\n" % f for f in faces)
put("FuzzMeshReader", "tet_ascii.ply", bytes([0]) + ply.encode())
obj = "".join("v %g %g %g\n" % v for v in tet) + "".join("f %d %d %d\n" % tuple(i + 1 for i in f) for f in faces)
put("FuzzMeshReader", "tet.obj", bytes([2]) + obj.encode())
stl = b"\0" * 80 + struct.pack("<I", 4) + b"".join(
    struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *tet[i]) for i in f) + b"\0\0" for f in faces)
put("FuzzMeshReader", "tet_binary.stl", bytes([1]) + stl)
stla = "solid t\n" + "".join("facet normal 0 0 0\nouter loop\n" + "".join("vertex %g %g %g\n" % tet[i] for i in f) +
                             "endloop\nendfacet\n" for f in faces) + "endsolid t\n"
put("FuzzMeshReader", "tet_ascii.stl", bytes([1]) + stla.encode())
# Scene, camera and style documents.
docs = small(glob.glob(os.path.join(root, "Examples", "*", "*.json")))
for p in docs:
    put("FuzzSceneDocument", "scene_" + os.path.basename(p), bytes([0]) + open(p, "rb").read())
put("FuzzSceneDocument", "camera.json", bytes([1]) + b'{"position":[3,2,4],"focal_point":[0,0,0],'
    b'"view_up":[0,1,0],"view_angle":30,"parallel":false,"parallel_scale":1}')
put("FuzzSceneDocument", "style.json", bytes([2]) + b'{"base":"sketchy","width":2,"strokes":3,'
    b'"randomness":0.5,"color":[0.2,0.1,0.1]}')
# Pipeline: a header and triangles (a tetrahedron; a cube; a thin sliver).
def triangles(points, tris, header):
    return bytes(header) + b"".join(struct.pack("<9f", *points[a], *points[b], *points[c]) for a, b, c in tris)
put("FuzzPipeline", "tet", triangles(tet, faces, [30, 150, 1, 1, 128, 64, 64, 0]))
cube = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
cube_tris = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6),
             (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
put("FuzzPipeline", "cube", triangles(cube, cube_tris, [200, 100, 2, 2, 60, 10, 200, 3]))
print("seeds written to", out)
