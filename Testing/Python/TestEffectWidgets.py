"""VTK's widgets placing the spatial effects (run under Xvfb): a recorded drag of a
vtkSphereWidget2 (vtkInteractorEventRecorder) moves the sphere effect's centre, the
Width array changes where the sphere went and where it left, and only the effect filter, the style stage and
the mapper run again; a box, a plane and a light widget set their effects; a pair that
does not fit is refused with a message.
    TestEffectWidgets.py FOOT_BONES.ply
"""
import math
import sys

import vtk
from vtkillustration import (vtkBoxEffect, vtkEffectWidgetBinding, vtkIllustrationView,
                             vtkLineDrawingMapper, vtkLineStyleFilter, vtkLitVolumeEffect,
                             vtkPlaneSweepEffect, vtkSphereEffect)
from vtkillustration.pipeline import DrawingPipeline

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("CHECK failed:", what)


reader = vtk.vtkPLYReader()
reader.SetFileName(sys.argv[1])
reader.Update()
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2

view = vtkIllustrationView()
sphere = vtkSphereEffect()
sphere.SetCenter(c[0] - 0.4 * r, c[1], c[2])
sphere.SetRadius(0.3 * r)
pipeline = DrawingPipeline(reader.GetOutputPort(), view, effect=sphere,
                           hidden=vtkLineStyleFilter.HIDDEN_OMIT)
effects, strokes = pipeline.effects, pipeline.strokes
mapper = vtkLineDrawingMapper()
mapper.SetInputConnection(strokes.GetOutputPort())
mapper.SetView(view)
runs = {}
for name, f in pipeline.stages:
    runs[name] = 0
    f.AddObserver("EndEvent", lambda *a, n=name: runs.__setitem__(n, runs[n] + 1))

actor = vtk.vtkActor2D()
actor.SetMapper(mapper)
renderer = vtk.vtkRenderer()
renderer.SetBackground(1, 1, 1)
renderer.AddActor2D(actor)
window = vtk.vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(500, 400)
window.SetOffScreenRendering(1)
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0], c[1], c[2] + 3.2 * r)
camera.SetViewUp(0, 1, 0)
renderer.ResetCameraClippingRange(x0, x1, y0, y1, z0, z1)
interactor = vtk.vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())
interactor.Initialize()

widget = vtk.vtkSphereWidget2()
widget.SetInteractor(interactor)
binding = vtkEffectWidgetBinding()
check(binding.Bind(widget, sphere), "a sphere widget binds to a sphere effect (%s)" % binding.GetLastError())
rep = widget.GetRepresentation()
check(max(abs(a - b) for a, b in zip(rep.GetCenter(), sphere.GetCenter())) < 1e-9 and
      abs(rep.GetRadius() - sphere.GetRadius()) < 1e-9, "the widget placed where the effect is")
rep.SetRepresentationToSurface()
widget.On()
window.Render()


def width_near(point):
    """The mean Width of the effect output's points within 0.25 r of `point`."""
    out = effects.GetOutput()
    w = out.GetPointData().GetArray("Width")
    near = [w.GetValue(i) for i in range(out.GetNumberOfPoints())
            if math.dist(out.GetPoint(i), point) < 0.25 * r]
    return sum(near) / len(near) if near else 0.0


target = (c[0] + 0.4 * r, c[1], c[2])
origin = tuple(sphere.GetCenter())
before_near_target, before_near_origin = width_near(target), width_near(origin)
before = dict(runs)
builds = mapper.GetNumberOfBuilds()


def display(point):
    coordinate = vtk.vtkCoordinate()
    coordinate.SetCoordinateSystemToWorld()
    coordinate.SetValue(*point)
    return coordinate.GetComputedDisplayValue(renderer)


# A recorded drag: press on the sphere's surface (its centre as seen), move it to the
# target's place on screen, release.
start, end = display(sphere.GetCenter()), display(target)
steps = 10
events = ["# StreamVersion 1.1",
          "MouseMoveEvent %d %d 0 0 0 0 0" % tuple(start),
          "LeftButtonPressEvent %d %d 0 0 0 0 0" % tuple(start)]
for k in range(1, steps + 1):
    x = round(start[0] + (end[0] - start[0]) * k / steps)
    y = round(start[1] + (end[1] - start[1]) * k / steps)
    events.append("MouseMoveEvent %d %d 0 0 0 0 0" % (x, y))
events.append("LeftButtonReleaseEvent %d %d 0 0 0 0 0" % tuple(end))
recorder = vtk.vtkInteractorEventRecorder()
recorder.SetInteractor(interactor)
recorder.ReadFromInputStringOn()
recorder.SetInputString("\n".join(events) + "\n")
recorder.Play()
window.Render()

moved = math.dist(sphere.GetCenter(), (c[0] - 0.4 * r, c[1], c[2]))
check(moved > 0.5 * r, "the drag moved the effect's centre (%.3f of %.3f)" % (moved, 0.8 * r))
check(binding.GetNumberOfUpdates() >= 2, "each step of the drag updated the effect (%d)" % binding.GetNumberOfUpdates())
# Width changed where the sphere went and where it left, each towards what the other had
# (the effect's look moved with the sphere).
after_near_target, after_near_origin = width_near(target), width_near(origin)
print("Width near the target %.2f -> %.2f, near the start %.2f -> %.2f" % (
    before_near_target, after_near_target, before_near_origin, after_near_origin))
check(abs(after_near_target - before_near_target) > 0.3 and
      abs(after_near_target - before_near_origin) < abs(before_near_target - before_near_origin),
      "the Width array changed where the sphere went")
check(abs(after_near_origin - before_near_origin) > 0.3, "the Width array changed where the sphere left")
check(runs["surface"] == before["surface"] and runs["lines"] == before["lines"] and
      runs["visibility"] == before["visibility"],
      "dragging re-executes neither the scene, the lines nor visibility (%r -> %r)" % (before, runs))
check(runs["effects"] > before["effects"] and runs["strokes"] > before["strokes"] and
      mapper.GetNumberOfBuilds() > builds,
      "dragging re-executes the effect filter, the styles and the mapper (%r -> %r)" % (before, runs))

# The other pairs set their effects from their representations.
box, box_widget = vtkBoxEffect(), vtk.vtkBoxWidget2()
box.SetBounds(-1, 1, -2, 2, -3, 3)
box_widget.SetInteractor(interactor)
box_binding = vtkEffectWidgetBinding()
check(box_binding.Bind(box_widget, box), "box binds")
check(max(abs(a - b) for a, b in zip(box_widget.GetRepresentation().GetBounds(), box.GetBounds())) < 1e-6,
      "the box widget placed on the effect's box")
box_widget.GetRepresentation().PlaceWidget([0, 2, 0, 4, 0, 6])
box_widget.InvokeEvent("InteractionEvent")
check(max(abs(a - b) for a, b in zip(box.GetBounds(), (0, 2, 0, 4, 0, 6))) < 1e-6,
      "the box effect follows its widget (%r)" % (box.GetBounds(),))
check(box_widget.GetRotationEnabled() == 0, "the box widget does not rotate (the effect's box is axis aligned)")

plane, plane_widget = vtkPlaneSweepEffect(), vtk.vtkImplicitPlaneWidget2()
plane_widget.SetInteractor(interactor)
plane_binding = vtkEffectWidgetBinding()
check(plane_binding.Bind(plane_widget, plane), "plane binds")
plane_widget.GetRepresentation().SetOrigin(1, 2, 3)
plane_widget.GetRepresentation().SetNormal(0, 1, 0)
plane_widget.InvokeEvent("EndInteractionEvent")
check(plane.GetOrigin() == (1.0, 2.0, 3.0) and abs(plane.GetDirection()[1] - 1) < 1e-9,
      "the plane sweep follows its widget (%r, %r)" % (plane.GetOrigin(), plane.GetDirection()))

lit, light_widget = vtkLitVolumeEffect(), vtk.vtkLightWidget()
light_widget.SetInteractor(interactor)
light_binding = vtkEffectWidgetBinding()
check(light_binding.Bind(light_widget, lit), "light binds")
light_widget.GetRepresentation().SetLightPosition([4, 5, 6])
light_widget.GetRepresentation().SetConeAngle(20)
light_widget.InvokeEvent("InteractionEvent")
check(lit.GetLight().GetPosition() == (4.0, 5.0, 6.0) and lit.GetLight().GetConeAngle() == 20,
      "the lit volume's light follows its widget")

wrong = vtkEffectWidgetBinding()
check(not wrong.Bind(vtk.vtkSphereWidget2(), box) and "cannot place" in wrong.GetLastError(),
      "a sphere widget cannot place a box effect (%s)" % wrong.GetLastError())
binding.Unbind()
check(binding.GetWidget() is None, "unbound")

if failures:
    print("TestEffectWidgets: %d failure(s)" % len(failures))
    sys.exit(1)
print("TestEffectWidgets: ok")
