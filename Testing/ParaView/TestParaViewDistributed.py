"""The plug-in in pvbatch under MPI draws what it draws in one process.

    python3 TestParaViewDistributed.py PVBATCH MPIEXEC PLUGIN EXAMPLE OUT_DIR FOOT.ply [DATA_DIR]

EXAMPLE is Examples/ParaView/pvbatch_drawing.py. Each case is drawn by one pvbatch
process and by two MPI ranks (the foot and ball by three too), over which RedistributeDataSet splits the triangles (the
pieces' seams cross the objects, so a naive feature-edge filter would draw them, and
each rank's occluders hide lines held by the other). The example numbers each object's
points and cells before the split (GenerateGlobalIds), and the two runs must write the
same SVG, byte for byte. The checks a user would make of drawings that differ are made
too, and are the only ones for a split without global ids (the foot and ball with
--no-global-ids, where paths may run the other way and dashes start at the other end):
- the same feature edges, as many of each type (a naive feature-edge filter draws the
  seams between the pieces as boundaries);
- the same visible line length, within 0.1 %;
- the same drawn segments of the visible lines: those found in one drawing only add up
  to under 0.5 % of the length (a visibility change bisected from the other end).
With a plane sweep on Width, whose segment is the whole scene's extent along the sweep,
the widths must agree too. Cases: the bundled foot bones (one object, with and without
the sweep), and the foot with a ball in front of its ankle (two objects, the ball's
triangles split too); with DATA_DIR (../shared/data), the Stanford
bunny (one object) and six structures of the brain atlas (a multi-object scene).
"""
import json
import math
import os
import re
import subprocess
import sys

pvbatch, mpiexec, plugin, example, out_dir, foot = sys.argv[1:7]
data = sys.argv[7] if len(sys.argv) > 7 else None
os.makedirs(out_dir, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "CHECK failed: ") + what)
    if not ok:
        failures.append(what)


def segments(svg):
    """Every drawn segment of the SVG's visible lines (end points sorted; the layers of
    hidden lines are left out: their dashes start where each path starts, and a path may
    start at its other end in a distributed run), and the number of paths."""
    text = open(svg).read()
    out, paths, layer = [], 0, ""
    for part in re.split(r'(<g [^>]*inkscape:label="[^"]*"[^>]*>)', text):
        label = re.match(r'<g [^>]*inkscape:label="([^"]*)"', part)
        if label:
            layer = label.group(1)
            continue
        if layer.endswith(" hidden"):
            continue
        for d in re.findall(r'<path d="([^"]*)"', part):
            paths += 1
            pts = [(float(x), float(y))
                   for x, y in re.findall(r"[ML]\s*(-?[\d.]+)[ ,](-?[\d.]+)", d)]
            out += [(min(p, q), max(p, q)) for p, q in zip(pts, pts[1:]) if p != q]
    return out, paths


def draw(name, meshes, ranks, extra):
    svg = os.path.join(out_dir, "%s_%d.svg" % (name, ranks))
    stats = os.path.join(out_dir, "%s_%d.json" % (name, ranks))
    command = [pvbatch, example, plugin] + meshes + ["-o", svg, "--stats", stats] + extra
    if ranks > 1:
        launch = [mpiexec, "-np", str(ranks), "--oversubscribe"]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            launch.append("--allow-run-as-root")
        command = launch + command
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         timeout=600)
    print(run.stdout.strip().splitlines()[-1] if run.stdout.strip() else "(no output)")
    check(run.returncode == 0 and os.path.isfile(svg),
          "%s: %d rank(s) drew %s (status %d)" % (name, ranks, svg, run.returncode))
    return svg if run.returncode == 0 and os.path.isfile(svg) else None


def compare(name, meshes, extra=(), strokes=True, ranks=(2,), identical=True):
    for n in ranks:
        compare_ranks(name, meshes, extra, strokes, n, identical)


def compare_ranks(name, meshes, extra, strokes, n, identical):
    serial = draw(name, meshes, 1, list(extra))
    parallel = draw(name, meshes, n, list(extra))
    if not serial or not parallel:
        return
    name = "%s (%d ranks)" % (name, n)
    if identical:
        with open(serial, "rb") as a, open(parallel, "rb") as b:
            check(a.read() == b.read(), "%s: the SVG is the one-process SVG, byte for byte" % name)
    # The feature edges, type by type: a seam between the pieces drawn as a boundary (or
    # a crease or contour along it missed) changes the counts.
    stats = [json.load(open(svg[:-4] + ".json")) for svg in (serial, parallel)]
    types = [st["edges_by_type"] for st in stats]
    check(types[0] == types[1], "%s: feature edges by type: %s (1 rank), %s (distributed)"
          % (name, types[0], types[1]))
    if "width" in stats[0]:
        # The sweep's segment spans the whole scene's extent, every rank's piece of it.
        w = [st.get("width", [0, 0, 0]) for st in stats]
        check(abs(w[0][2] - w[1][2]) < 5e-3 * w[0][2] and abs(w[0][0] - w[1][0]) < 1e-2 and
              abs(w[0][1] - w[1][1]) < 1e-2,
              "%s: the effect's Width (min, max, mean) %s (1 rank), %s (n ranks)" % (name, w[0], w[1]))
    if not strokes:
        return  # (variable widths are written as outlines, whose joins follow the paths)
    a, paths_a = segments(serial)
    b, paths_b = segments(parallel)
    length_a = sum(math.dist(p, q) for p, q in a)
    length_b = sum(math.dist(p, q) for p, q in b)
    check(length_a > 500, "%s: the drawing has lines (%.0f px)" % (name, length_a))
    relative = abs(length_a - length_b) / max(length_a, 1e-9)
    check(relative < 1e-3, "%s: visible length %.2f px (1 rank) vs %.2f px (n ranks): %.4f %%"
          % (name, length_a, length_b, 100 * relative))
    set_a, set_b = set(a), set(b)
    only = sum(math.dist(p, q) for p, q in set_a ^ set_b)
    check(only < 5e-3 * length_a,
          "%s: %d of %d segments the same; those in one drawing only: %.2f px (%.4f %%); "
          "%d and %d paths" % (name, len(set_a & set_b), len(set_a | set_b), only,
                               100 * only / max(length_a, 1e-9), paths_a, paths_b))


def write_ball(path, center=(-1.5, 1.5, 1.0), radius=1.4, rings=24, sectors=48):
    """A UV sphere as an ASCII PLY: a second object in front of the foot's ankle."""
    points = [(center[0], center[1], center[2] + radius)]
    for i in range(1, rings):
        theta = math.pi * i / rings
        for j in range(sectors):
            phi = 2 * math.pi * j / sectors
            points.append((center[0] + radius * math.sin(theta) * math.cos(phi),
                           center[1] + radius * math.sin(theta) * math.sin(phi),
                           center[2] + radius * math.cos(theta)))
    points.append((center[0], center[1], center[2] - radius))
    ring = lambda i, j: 1 + (i - 1) * sectors + j % sectors  # noqa: E731
    faces = [(0, ring(1, j), ring(1, j + 1)) for j in range(sectors)]
    for i in range(1, rings - 1):
        for j in range(sectors):
            faces.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)))
            faces.append((ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)))
    last = len(points) - 1
    faces += [(ring(rings - 1, j + 1), ring(rings - 1, j), last) for j in range(sectors)]
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
                "end_header\n" % (len(points), len(faces)))
        f.writelines("%.6f %.6f %.6f\n" % p for p in points)
        f.writelines("3 %d %d %d\n" % t for t in faces)


compare("foot", [foot], ["--from", "1,0.6,1", "--up", "0,1,0"])
ball = os.path.join(out_dir, "ball.ply")
write_ball(ball)
compare("foot_and_ball", [foot, ball], ["--from", "1,0.6,1", "--up", "0,1,0", "--hidden", "dashed"],
        ranks=(2, 3))
compare("foot_and_ball_no_ids", [foot, ball],
        ["--from", "1,0.6,1", "--up", "0,1,0", "--hidden", "dashed", "--no-global-ids"],
        identical=False)
compare("foot_sweep", [foot], ["--from", "1,0.6,1", "--up", "0,1,0", "--sweep", "1,0,0"],
        strokes=False)
if data and os.path.isdir(os.path.join(data, "meshes")):
    compare("bunny", [os.path.join(data, "meshes", "stanford_bunny.ply")],
            ["--from", "0,0,1", "--up", "0,1,0"])
    atlas = os.path.join(data, "anatomy", "spl_brain_atlas")
    parts = sorted(f for f in os.listdir(atlas) if f[:4] in ("0004", "0011", "0012", "0013",
                                                              "0017", "0018"))
    compare("brain", [os.path.join(atlas, f) for f in parts], ["--hidden", "dashed"])
else:
    print("no shared data: the bunny and brain cases are skipped")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("TestParaViewDistributed: all checks passed")
