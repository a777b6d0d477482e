"""The bad-input matrix: hundreds of malformed inputs and misused options, generated here,
each run through `illustrate`. Every case must give a non-zero exit (1 for bad input, 2 for
a usage error) without a crash or a hang, an error message whose first line starts with
"illustrate: error:" and names the file, key or option, no output file, no temporary file
left behind, and an earlier output in the same folder untouched.

    TestBadInputs.py ILLUSTRATE EXAMPLE_MESH [--list]
"""
import json
import os
import struct
import subprocess
import sys
import tempfile

ILLUSTRATE = sys.argv[1]
EXAMPLE = sys.argv[2]
failures = []
cases = []


def case(name, args, needle, files=None, code=None):
    """args: the arguments after `render` (OUT stands for the output); files: name -> bytes
    written into the case's folder first; needle: text the error must contain."""
    cases.append((name, args, needle, files or {}, code))


# ---- Meshes: every format, empty, truncated, garbage, non-finite, bad indices.
tet = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def ply_ascii(points=tet, tris=faces, extra_header=""):
    return ("ply\nformat ascii 1.0\n%selement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
            % (extra_header, len(points), len(tris)) +
            "".join("%r %r %r\n" % tuple(p) for p in points) +
            "".join("3 %d %d %d\n" % f for f in tris)).encode()


def ply_binary(points=tet, tris=faces):
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
            "property float y\nproperty float z\nelement face %d\n"
            "property list uchar int vertex_indices\nend_header\n" % (len(points), len(tris))).encode()
    return head + b"".join(struct.pack("<3f", *p) for p in points) + b"".join(
        struct.pack("<B3i", 3, *f) for f in tris)


def stl_binary(points=tet, tris=faces, count=None):
    body = b"".join(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *points[i]) for i in f) +
                    b"\0\0" for f in tris)
    return b"\0" * 80 + struct.pack("<I", len(tris) if count is None else count) + body


def stl_ascii(points=tet, tris=faces):
    return ("solid t\n" + "".join("facet normal 0 0 0\nouter loop\n" + "".join(
        "vertex %r %r %r\n" % tuple(points[i]) for i in f) + "endloop\nendfacet\n" for f in tris) +
        "endsolid t\n").encode()


def obj(points=tet, tris=faces):
    return ("".join("v %r %r %r\n" % tuple(p) for p in points) +
            "".join("f %d %d %d\n" % tuple(i + 1 for i in f) for f in tris)).encode()


def vtp(points=tet, tris=faces, npoints=None):
    pts = " ".join("%r %r %r" % tuple(p) for p in points)
    conn = " ".join("%d %d %d" % f for f in tris)
    offs = " ".join(str(3 * (k + 1)) for k in range(len(tris)))
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">'
            '<PolyData><Piece NumberOfPoints="%d" NumberOfPolys="%d"><Points>'
            '<DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray></Points>'
            '<Polys><DataArray type="Int32" Name="connectivity" format="ascii">%s</DataArray>'
            '<DataArray type="Int32" Name="offsets" format="ascii">%s</DataArray></Polys>'
            '</Piece></PolyData></VTKFile>\n' % (npoints if npoints is not None else len(points),
                                               len(tris), pts, conn, offs)).encode()


good = {"ply": ply_binary(), "stl": stl_binary(), "obj": obj(), "vtp": vtp()}


def vtp_labels(array):
    # The tetrahedron with a cell array L given as a <DataArray> element.
    return vtp().replace(b"<Polys>", b"<CellData>" + array.encode() + b"</CellData><Polys>")
nan_pts = [(float("nan"), 0, 0)] + tet[1:]
inf_pts = [(float("inf"), 0, 0)] + tet[1:]
far_pts = [(1e30, 0, 0)] + tet[1:]
bad_tris = [(0, 1, 9)] + faces[1:]
neg_tris = [(0, 1, -1)] + faces[1:]
makers = {"ply": [ply_binary, ply_ascii], "stl": [stl_binary, stl_ascii], "obj": [obj], "vtp": [vtp]}
for ext, fns in makers.items():
    name = "m." + ext
    case(ext + " empty", [name, "-o", "OUT"], name, {name: b""})
    case(ext + " garbage", [name, "-o", "OUT"], name, {name: bytes(range(256)) * 4})
    case(ext + " text garbage", [name, "-o", "OUT"], name, {name: b"hello world\n" * 10})
    data = good[ext]
    for frac in (0.1, 0.3, 0.5, 0.7, 0.9, 0.97):
        cut = data[:max(1, int(len(data) * frac))]
        if ext == "obj" and cut.endswith(b"\n"):
            cut = cut[:-1]  # a whole line less is still a valid OBJ: cut one mid-line
        if ext in ("obj",) and frac < 0.5:
            continue  # the vertices alone, without faces: refused as "no polygons" below
        case("%s truncated %.0f%%" % (ext, 100 * frac), [name, "-o", "OUT"], name, {name: cut})
    for fn in fns:
        kind = fn.__name__
        case(kind + " NaN", [name, "-o", "OUT"], name, {name: fn(points=nan_pts)})
        case(kind + " inf", [name, "-o", "OUT"], name, {name: fn(points=inf_pts)})
        case(kind + " beyond 1e18", [name, "-o", "OUT"], name, {name: fn(points=far_pts)})
        if ext != "stl":
            case(kind + " index out of range", [name, "-o", "OUT"], name, {name: fn(tris=bad_tris)})
            case(kind + " negative index", [name, "-o", "OUT"], name, {name: fn(tris=neg_tris)})
        case(kind + " no faces", [name, "-o", "OUT"], name, {name: fn(tris=[])})
case("stl count too large", ["m.stl", "-o", "OUT"], "m.stl", {"m.stl": stl_binary(count=1000)})
case("stl count too small", ["m.stl", "-o", "OUT"], "m.stl", {"m.stl": stl_binary(count=1)})
case("stl solid header truncated", ["m.stl", "-o", "OUT"], "m.stl",
     {"m.stl": b"solid " + stl_binary()[6:-20]})
for what, array in (
        ("string", '<DataArray type="String" Name="L" format="ascii">97 0 98 0 99 0 100 0</DataArray>'),
        ("3 components", '<DataArray type="Float32" Name="L" NumberOfComponents="3" format="ascii">'
                         + " ".join(["1"] * 12) + '</DataArray>'),
        ("nan", '<DataArray type="Float32" Name="L" format="ascii">1 nan 2 3</DataArray>'),
        ("beyond 2^53", '<DataArray type="Int64" Name="L" format="ascii">4611686018427387904 '
                        '4611686018427387905 1 2</DataArray>')):
    case("label array " + what, ["m.vtp", "--label-array", "L", "-o", "OUT"], "label array",
         {"m.vtp": vtp_labels(array)})
case("obj mixed face forms", ["m.obj", "-o", "OUT"], "m.obj",
     {"m.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 4\n"})
case("obj words", ["m.obj", "-o", "OUT"], "m.obj", {"m.obj": b"v abc def ghi\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"})
case("obj huge index", ["m.obj", "-o", "OUT"], "m.obj",
     {"m.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"})
case("vtp claims more points", ["m.vtp", "-o", "OUT"], "m.vtp", {"m.vtp": vtp(npoints=1000000000)})
case("ply long header line", ["m.ply", "-o", "OUT"], "m.ply",
     {"m.ply": ply_ascii(extra_header="comment " + "x" * 100000 + "\n")})
specks = [(i % 1000 + d[0], i // 1000 + d[1], 0.0) for i in range(100001)
          for d in ((0, 0), (0.1, 0), (0, 0.1))]
case("--split-parts into more than 100000 parts", ["m.ply", "--split-parts", "-o", "OUT"],
     "100000", {"m.ply": ply_binary(points=specks,
                                    tris=[(3 * i, 3 * i + 1, 3 * i + 2) for i in range(100001)])})
case("ply every face degenerate", ["m.ply", "-o", "OUT"], "m.ply",
     {"m.ply": ply_ascii(points=[(0, 0, 0), (1, 1, 1), (2, 2, 2)], tris=[(0, 1, 2)])})
# ASCII bodies with bytes that are neither values nor white space. (Faces before the
# vertices and long lines are valid PLY, read by our reader: TestPLYReader.)
case("ply ascii NUL in a line", ["m.ply", "-o", "OUT"], "m.ply",
     {"m.ply": ply_ascii().replace(b"1 0 0\n", b"1\0\0 0 0\n", 1)})
case("ply ascii control byte", ["m.ply", "-o", "OUT"], "m.ply",
     {"m.ply": ply_ascii().replace(b"\n0 1 0", b"\n0\x0b 1 0", 1)})
for body in (b"", b"\0" * 12, b"glTF", b"glTF\x02\0\0\0\xff\xff\xff\xff", b"{", b"[]", b"{}",
             b'{"asset":{"version":"2.0"}}', b'{"asset":{"version":"1.0"},"nodes":[]}',
             b"[" * 10000 + b"]" * 10000):
    for ext in ("gltf", "glb"):
        name = "s." + ext
        case("%s %r" % (ext, body[:20]), [name, "-o", "OUT"], name, {name: body})
deep = b'{"asset":{"version":"2.0"},"extras":' + b"[" * 200000 + b"]" * 200000 + b"}"
case("gltf JSON 200000 deep", ["s.gltf", "-o", "OUT"], "s.gltf", {"s.gltf": deep})
deep_chunk = deep + b" " * ((4 - len(deep) % 4) % 4)
case("glb JSON 200000 deep", ["s.glb", "-o", "OUT"], "s.glb", {"s.glb": b"glTF" + struct.pack(
    "<II", 2, 20 + len(deep_chunk)) + struct.pack("<I", len(deep_chunk)) + b"JSON" + deep_chunk})
# Parent transforms whose product overflows (each scale 1e200 is finite).
cube = ('{"asset": {"version": "2.0"}, "scenes": [{"nodes": [2]}], "nodes": [{"mesh": 0}, '
        '{"children": [0], "matrix": [1e200,0,0,0, 0,1e200,0,0, 0,0,1e200,0, 0,0,0,1]}, '
        '{"children": [1], "matrix": [1e200,0,0,0, 0,1e200,0,0, 0,0,1e200,0, 0,0,0,1]}], '
        '"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "buffers": [{"byteLength": 36, '
        '"uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}], '
        '"bufferViews": [{"buffer": 0, "byteLength": 36}], "accessors": [{"bufferView": 0, '
        '"componentType": 5126, "type": "VEC3", "count": 3, "min": [0, 0, 0], "max": [1, 1, 0]}]}')
case("gltf transforms overflowing", ["s.gltf", "-o", "OUT"], "s.gltf", {"s.gltf": cube.encode()})
case("missing mesh", ["nothere.ply", "-o", "OUT"], "nothere.ply")
case("mesh is a folder", ["adir", "-o", "OUT"], "adir", {"adir/": b""})
case("unknown mesh extension", ["m.xyz", "-o", "OUT"], "m.xyz", {"m.xyz": b"1 2 3"})

# ---- Scene documents: syntax, types, ranges, nesting, reserved names.
docs = {
    "not json": b"this is not json",
    "trailing garbage": b'{"version": 1} trailing',
    "two objects": b'{"version": 1}{"version": 1}',
    "array": b"[1, 2, 3]",
    "empty": b"",
    "deep": b'{"version": 1, "effects": ' + b'{"type": "group", "children": [' * 5000 +
            b"]}" * 5000 + b"}",
    "deep arrays": b'{"version": 1, "x": ' + b"[" * 100000 + b"]" * 100000 + b"}",
}
for k, v in [("version", '"one"'), ("version", "99"), ("effects", "3"), ("styles", "[]"),
             ("objects", '"x"'), ("camera", "[]"), ("strokes", "1"), ("attributes", "[1]"),
             ("animation", '"fast"'), ("unknown_section", "{}")]:
    docs["%s=%s" % (k, v)] = ('{"version": 1, "%s": %s}' % (k, v)).encode() if k != "version" else \
        ('{"version": %s}' % v).encode()
effects = [
    {"type": "sphere", "name": "s", "center": [0, 0], "radius": 1, "attribute": "Width"},
    {"type": "sphere", "name": "s", "center": [0, 0, 0], "radius": -1, "attribute": "Width"},
    {"type": "sphere", "name": "s", "center": [0, 0, 0], "radius": 1, "attribute": "PathParameter"},
    {"type": "sphere", "name": "s", "center": [0, 0, 0], "radius": 1, "attribute": "Width", "fP": [[2, 1]]},
    {"type": "plane_sweep", "name": "p", "origin": [0, 0, 0], "direction": [0, 0, 0], "attribute": "Width"},
    {"type": "box", "name": "b", "bounds": [1, 0, 0, 1, 0, 1], "attribute": "Width"},
    {"type": "no_such_effect"},
    {"type": "group", "blend": "nope", "children": []},
]
for i, e in enumerate(effects):
    docs["effect %d" % i] = json.dumps({"version": 1, "effects": e}).encode()
cameras = [
    {"position": [0, 0, 0], "focal_point": [0, 0, 0], "view_up": [0, 1, 0]},
    {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 0, 0]},
    {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 0, 1]},
    {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 0},
    {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 200},
    {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "parallel_scale": 1e-300,
     "parallel": True},
    {"position": [0, 0, "x"], "focal_point": [0, 0, 0], "view_up": [0, 1, 0]},
]
for i, c in enumerate(cameras):
    docs["camera %d" % i] = json.dumps({"version": 1, "camera": c}).encode()
styles = [{"base": "nope"}, {"width": -1}, {"width": 1e308}, {"dash": [-1, 2]}, {"strokes": 100000},
          {"tool_angle": "x"}, {"color": [1, 2]}, {"base": "sketchy", "randomness": -3}]
for i, st in enumerate(styles):
    docs["style %d" % i] = json.dumps({"version": 1, "styles": {"default": st}}).encode()
tracks = [
    {"target": "camera.position", "keys": []},
    {"target": "nothing.here", "keys": [{"time": 0, "value": 1}]},
    {"target": "strokes.line_width", "keys": [{"time": "x", "value": 1}]},
    {"target": "strokes.line_width", "keys": [{"time": 0, "value": [1, 2]}]},
    {"target": "strokes.line_width", "interpolation": "cubic", "keys": [{"time": 0, "value": 1}]},
]
for i, t in enumerate(tracks):
    docs["track %d" % i] = json.dumps({"version": 1, "animation": {"tracks": [t]}}).encode()
for name, body in docs.items():
    case("scene " + name, [EXAMPLE, "--effects", "doc.json", "-o", "OUT"], "doc.json", {"doc.json": body})

for key, value in (("occludes", "no"), ("occludes", 2), ("hidden", "sometimes"), ("hidden", 1)):
    case("scene objects.%s = %r" % (key, value), [EXAMPLE, "--effects", "doc.json", "-o", "OUT"],
         "objects.foot_bones_26." + key,
         {"doc.json": json.dumps({"version": 1, "objects": {"foot_bones_26": {key: value}}}).encode()})
case("--context without a value", [EXAMPLE, "-o", "OUT", "--context"], "--context", code=2)
for opt, v in (("--background", "2,0,0"), ("--background", "a,b,c"), ("--background", "1,1"),
               ("--up", "0,0,0"), ("--up", "0,0,1"), ("--up", "nan,1,0"), ("--randomness", "-1")):
    case("%s %s" % (opt, v), [EXAMPLE, "-o", "OUT", "--view", "front", opt, v], opt, code=2)
for opt, v in (("--color", "x=1,1"), ("--color", "*=1,2,0"), ("--color", "=0,0,0"), ("--color", "*"),
               ("--width", "*=-1"), ("--width", "*=nan"), ("--width", "*=2x")):
    case("%s %s" % (opt, v), [EXAMPLE, "-o", "OUT", opt, v], opt, code=2)
case("--color matching nothing", [EXAMPLE, "-o", "OUT", "--color", "no*such=1,0,0"], "no*such", code=2)
case("--randomness without --style", [EXAMPLE, "-o", "OUT", "--randomness", "2"], "--style", code=2)
case("anatomical view without --orientation", [EXAMPLE, "-o", "OUT", "--view", "anterior"],
     "--orientation", code=2)
case("world view with --orientation", [EXAMPLE, "-o", "OUT", "--view", "front", "--orientation", "LPS"],
     "superior", code=2)
case("--orientation XYZ", [EXAMPLE, "-o", "OUT", "--orientation", "XYZ"], "--orientation", code=2)
case("--azimuth with a camera file", [EXAMPLE, "-o", "OUT", "--azimuth", "10", "--camera", "cam.json"],
     "--azimuth", {"cam.json": json.dumps({"position": [0, 0, 5], "focal_point": [0, 0, 0]}).encode()},
     code=2)
case("--min-part-triangles without --split-parts", [EXAMPLE, "-o", "OUT", "--min-part-triangles", "5"],
     "--split-parts", code=2)
case("--min-part-triangles dropping every part", [EXAMPLE, "-o", "OUT", "--split-parts",
     "--min-part-triangles", "100000000"], "every part")
for opt, v in (("--min-part-triangles", "-1"), ("--min-part-triangles", "2.5"), ("--elevation", "90"), ("--zoom", "0"), ("--azimuth", "nan"), ("--hidden-width", "-1"),
               ("--hidden-width", "11")):
    case("%s %s" % (opt, v), [EXAMPLE, "-o", "OUT", opt, v], opt, code=2)
for opt in ("--only", "--exclude", "--context"):
    case(opt + " matching nothing", [EXAMPLE, "-o", "OUT", opt, "no*such"], "no*such", code=2)
case("scene objects.visible = 'no'", [EXAMPLE, "--effects", "doc.json", "-o", "OUT"],
     "objects.foot_bones_26.visible",
     {"doc.json": json.dumps({"version": 1, "objects": {"foot_bones_26": {"visible": "no"}}}).encode()})

# Settings for objects the scene does not have (misspelt, or parts without --split-parts).
unknown = {
    "objects.foot_bones_26/part 99": {"objects": {"foot_bones_26/part 99": {"width": 2}}},
    "objects.foot_bone": {"objects": {"foot_bone": {"color": [1, 0, 0]}}},
    "objects.toes": {"objects": {"toes": {"parent": "foot_bones_26"}}},
    "styles.foot_bones_2": {"styles": {"foot_bones_2": "sketchy"}},
    "animation.tracks[0].target": {"animation": {"tracks": [
        {"target": "objects.nobody.width", "keys": [{"time": 0, "value": 1}, {"time": 1, "value": 2}]}]}},
}
for path, body in unknown.items():
    body["version"] = 1
    case("scene names no object: " + path, [EXAMPLE, "--effects", "doc.json", "-o", "OUT"],
         path + ": no object of the scene", {"doc.json": json.dumps(body).encode()})

# ---- Camera files.
for i, c in enumerate(cameras):
    case("camera file %d" % i, [EXAMPLE, "--camera", "cam.json", "-o", "OUT"], "cam.json",
         {"cam.json": json.dumps(c).encode()})
case("camera file garbage", [EXAMPLE, "--camera", "cam.json", "-o", "OUT"], "cam.json",
     {"cam.json": b"\0\1\2"})
case("camera file is a FIFO", [EXAMPLE, "--camera", "fifo.json", "-o", "OUT"], "fifo.json",
     {"fifo.json": None})
case("camera file missing", [EXAMPLE, "--camera", "none.json", "-o", "OUT"], "none.json")

# ---- Options: every numeric option with values out of range or not numbers.
numeric = {"--size": ["0x10", "10x0", "axb", "100000x100", "10", "-5x-5", "nanxnan"],
           "--dpi": ["0", "-1", "nan", "inf", "1e9", "x"], "--crease": ["-1", "181", "nan", "x"],
           "--line-width": ["-1", "1e9", "nan"], "--threads": ["0", "-2", "1.5", "100000"],
           "--frame": ["-1", "1.5", "x"], "--min-path-length": ["-1", "nan", "x", "1e9"], "--fps": ["0", "-3", "nan"], "--time": ["nan", "x"]}
for opt, values in numeric.items():
    for v in values:
        case("option %s %s" % (opt, v), [EXAMPLE, opt, v, "-o", "OUT"], opt, code=2)
for opt in ("--size", "--dpi", "--effects", "--camera", "--style", "--view", "--hidden", "-o"):
    case("option %s without a value" % opt, [EXAMPLE, "-o", "OUT", opt], opt, code=2)
for opt, v in (("--view", "sideways"), ("--hidden", "invisible"), ("--style", ""),
               ("--style", "no_such_style"), ("--label-array", "NoSuchArray"), ("--bogus", "1"),
               ("--animation", "Walk")):
    case("option %s %r" % (opt, v), [EXAMPLE, opt, v, "-o", "OUT"], opt if v == "" or opt in (
        "--bogus", "--view", "--hidden", "--animation") else v)
case("option given twice", [EXAMPLE, "-o", "OUT", "--size", "10x10", "--size", "20x20"], "--size",
     code=2)
case("an option of animate", [EXAMPLE, "-o", "OUT", "--resume"], "--resume", code=2)
case("--time without glTF", [EXAMPLE, "-o", "OUT", "--time", "1"], "--time", code=2)
for ext in ("txt", "svgz", "", "jpg"):
    case("output extension %r" % ext, [EXAMPLE, "-o", "out." + ext if ext else "out"],
         "out", code=None)
case("output folder missing", [EXAMPLE, "-o", "no/such/out.svg"], "out.svg")
case("output is the mesh", ["m.ply", "-o", "m.ply"], "m.ply", {"m.ply": ply_binary()})
case("lines is the effects file", [EXAMPLE, "--effects", "e.json", "--lines", "e.json", "-o", "OUT"],
     "e.json", {"e.json": b'{"version": 1}'})
case("lines not vtp", [EXAMPLE, "--lines", "l.txt", "-o", "OUT"], "l.txt")
case("no mesh", ["-o", "OUT"], "mesh", code=2)


def run_case(root, index, c):
    name, args, needle, files, code = c
    folder = os.path.join(root, "case%03d" % index)
    os.makedirs(folder)
    for fname, body in files.items():
        path = os.path.join(folder, fname)
        if fname.endswith("/"):
            os.makedirs(path)
        elif body is None:
            os.mkfifo(path)
        else:
            open(path, "wb").write(body)
    earlier = os.path.join(folder, "earlier.svg")
    open(earlier, "w").write("<svg/>\n")
    out = "out.svg"
    argv = [ILLUSTRATE, "render"] + [out if a == "OUT" else a for a in args] + ["--quiet"]
    try:
        p = subprocess.run(argv, cwd=folder, capture_output=True, text=True, timeout=60,
                           errors="replace")
    except subprocess.TimeoutExpired:
        return "hangs (over 60 s)"
    problems = []
    first = p.stderr.splitlines()[0] if p.stderr.strip() else ""
    if p.returncode < 0 or p.returncode >= 128:
        problems.append("crash (rc %d): %s" % (p.returncode, p.stderr.strip()[-300:]))
    elif p.returncode == 0:
        problems.append("exit 0")
    elif code is not None and p.returncode != code:
        problems.append("exit %d, not %d" % (p.returncode, code))
    if not first.startswith("illustrate: error: "):
        problems.append("no error line (%r)" % p.stderr[:200])
    elif needle not in p.stderr:
        problems.append("the message does not name %r: %r" % (needle, first[:200]))
    if len(first) > 600:
        problems.append("an error line of %d characters" % len(first))
    for f in os.listdir(folder):
        if ".part" in f or ".pending" in f:
            problems.append("left %s" % f)
    written = [a for a in argv if a.startswith("out")]
    if p.returncode != 0:
        for w in written:
            if os.path.exists(os.path.join(folder, w)):
                problems.append("wrote %s" % w)
    if open(earlier).read() != "<svg/>\n":
        problems.append("changed an earlier output")
    return "; ".join(problems)


with tempfile.TemporaryDirectory() as tmp:
    if "--list" in sys.argv:
        for c in cases:
            print(c[0])
        sys.exit(0)
    for i, c in enumerate(cases):
        why = run_case(tmp, i, c)
        if why:
            failures.append("%s: %s" % (c[0], why))
            print("FAILED", c[0] + ":", why, file=sys.stderr)
print("TestBadInputs: %d case(s), %d failure(s)" % (len(cases), len(failures)))
sys.exit(1 if failures else 0)
