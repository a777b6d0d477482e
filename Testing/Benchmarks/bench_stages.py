#!/usr/bin/env python3
"""In-process stage benchmark from Python (not a test): a mesh read once, then drawn N
times by a fresh pipeline each time (scene stage, extraction, chaining, visibility with
occluder culling on or off). Prints the median, the fastest and the slowest seconds of
each stage, and of the four together, as JSON. Pair two builds by running this script from each in
turn (for example under farm-bench), and compare the medians.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Testing/Benchmarks/bench_stages.py MESH.ply [N] [CULL]

N: drawings (default 5). CULL: 1 (default) to cull the occluders, 0 not to.
"""
import json
import statistics
import sys
import time

from vtkillustration import vtkIllustrationMeshReader, vtkIllustrationView
from vtkillustration.pipeline import DrawingPipeline

mesh = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 5
cull = (sys.argv[3] != "0") if len(sys.argv) > 3 else True
reader = vtkIllustrationMeshReader()
reader.SetFileName(mesh)
reader.Update()
view = vtkIllustrationView()
view.SetNamedView("iso", reader.GetOutputDataObject(0), True)
times = {k: [] for k in ("scene", "extract", "chain", "visibility", "total")}
for _ in range(n):
    p = DrawingPipeline(reader.GetOutputPort(), view)  # (its strokes are not drawn here)
    p.visibility.SetCullOccluders(cull)
    t0 = time.perf_counter()
    p.surface.Update()
    t1 = time.perf_counter()
    p.lines.Update()
    t2 = time.perf_counter()
    p.paths.Update()
    t3 = time.perf_counter()
    p.visibility.Update()
    t4 = time.perf_counter()
    for key, value in zip(times, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t4 - t0)):
        times[key].append(value)
print(json.dumps({"mesh": mesh, "drawings": n, "cull": cull,
                  "median": {k: round(statistics.median(v), 4) for k, v in times.items()},
                  "fastest": {k: round(min(v), 4) for k, v in times.items()},
                  "slowest": {k: round(max(v), 4) for k, v in times.items()}}))
