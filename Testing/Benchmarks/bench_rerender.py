#!/usr/bin/env python3
"""Re-render benchmark from Python (not a test): a mesh drawn once, then re-drawn after a
camera move (extraction, chaining, visibility and effects re-execute; the scene stage and
the BVH are kept) and after an effect change (only the effect filter re-executes).
Prints the median seconds of each over N repetitions, as JSON.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Testing/Benchmarks/bench_rerender.py MESH.ply [N]
"""
import json
import statistics
import sys
import time

from vtkillustration import vtkIllustrationMeshReader, vtkIllustrationView, vtkSphereEffect
from vtkillustration.pipeline import DrawingPipeline

mesh = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 10
reader = vtkIllustrationMeshReader()
reader.SetFileName(mesh)
reader.Update()
view = vtkIllustrationView()
view.SetNamedView("iso", reader.GetOutputDataObject(0), True)
bounds = [0.0] * 6
reader.GetOutputDataObject(0).GetBounds(bounds)
x0, x1, y0, y1, z0, z1 = bounds
sphere = vtkSphereEffect()
sphere.SetCenter((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
sphere.SetRadius((x1 - x0) / 3)
pipeline = DrawingPipeline(reader.GetOutputPort(), view, effect=sphere)
effects = pipeline.effects  # (the strokes are not drawn here)

t = time.perf_counter()
effects.Update()
first = time.perf_counter() - t
camera, effect = [], []
for i in range(n):
    view.GetCamera().Azimuth(2.0)
    t = time.perf_counter()
    effects.Update()
    camera.append(time.perf_counter() - t)
for i in range(n):
    sphere.SetRadius(sphere.GetRadius() * 1.01)
    t = time.perf_counter()
    effects.Update()
    effect.append(time.perf_counter() - t)
print(json.dumps({"mesh": mesh, "first_frame": round(first, 4),
                  "camera_move": round(statistics.median(camera), 4),
                  "effect_change": round(statistics.median(effect), 4),
                  "lines": effects.GetOutput().GetNumberOfLines()}))
