"""Latency of dragging a sphere effect's widget (not a test): the bunny's drawing in a
render window (vtkLineDrawingMapper, under Xvfb), its sphere effect's vtkSphereWidget2
moved across it in N steps, each step an interaction event and a render, as a drag
makes them. Prints the line points drawn, the drag's frames per second, and for scale
a camera move's redraw (lines, visibility, effects and styles again) in the same run.
    xvfb-run -a python3 Testing/Benchmarks/bench_widget_drag.py MESH.ply [STEPS]
See Docs/UserGuide.md, "In a VTK render window".
"""
import math
import statistics
import sys
import time

import vtk
from vtkillustration import (vtkEffectWidgetBinding, vtkIllustrationMeshReader, vtkIllustrationView,
                             vtkLineDrawingMapper, vtkSphereEffect)
from vtkillustration.pipeline import DrawingPipeline

mesh, steps = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
reader = vtkIllustrationMeshReader()
reader.SetFileName(mesh)
reader.Update()
bounds = [0.0] * 6
reader.GetOutput().GetBounds(bounds)
x0, x1, y0, y1, z0, z1 = bounds
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2
view = vtkIllustrationView()
sphere = vtkSphereEffect()
sphere.SetCenter(c[0] - 0.5 * r, c[1], c[2])
sphere.SetRadius(0.3 * r)
pipeline = DrawingPipeline(reader.GetOutputPort(), view, effect=sphere)
visibility, strokes = pipeline.visibility, pipeline.strokes
mapper = vtkLineDrawingMapper()
mapper.SetInputConnection(strokes.GetOutputPort())
mapper.SetView(view)
actor = vtk.vtkActor2D()
actor.SetMapper(mapper)
renderer = vtk.vtkRenderer()
renderer.AddActor2D(actor)
window = vtk.vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(1024, 768)
window.SetOffScreenRendering(1)
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 0.8 * r, c[1] + 0.8 * r, c[2] + 2.8 * r)
interactor = vtk.vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
widget = vtk.vtkSphereWidget2()
widget.SetInteractor(interactor)
binding = vtkEffectWidgetBinding()
binding.Bind(widget, sphere)
widget.On()
window.Render()
points = visibility.GetOutput().GetNumberOfPoints()
rep = widget.GetRepresentation()
drag = []
for k in range(steps):
    t0 = time.perf_counter()
    rep.SetCenter(c[0] - 0.5 * r + r * k / steps, c[1], c[2])
    widget.InvokeEvent("InteractionEvent")
    window.Render()
    drag.append(time.perf_counter() - t0)
# The same steps without drawing: the effect and style stages alone; and a render that
# changes nothing (the window's own cost: software OpenGL under Xvfb).
stages = []
for k in range(steps):
    t0 = time.perf_counter()
    rep.SetCenter(c[0] + 0.5 * r - r * k / steps, c[1], c[2])
    widget.InvokeEvent("InteractionEvent")
    strokes.Update()
    stages.append(time.perf_counter() - t0)
idle = []
for k in range(10):
    t0 = time.perf_counter()
    window.Render()
    idle.append(time.perf_counter() - t0)
orbit = []
for k in range(10):
    t0 = time.perf_counter()
    camera.Azimuth(2)
    window.Render()
    orbit.append(time.perf_counter() - t0)
print("line points %d; drag: %.1f frames/s (median %.4f s a step, %d steps, %d effect updates); "
      "effect and styles alone: %.1f /s (%.4f s); a render without a change: %.4f s; "
      "camera move: %.1f frames/s (median %.4f s)" % (
          points, 1 / statistics.median(drag), statistics.median(drag), steps,
          binding.GetNumberOfUpdates(), 1 / statistics.median(stages), statistics.median(stages),
          statistics.median(idle), 1 / statistics.median(orbit), statistics.median(orbit)))
