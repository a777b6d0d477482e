"""VTK's widgets placing the spatial effects (run under Xvfb): a recorded drag of a
vtkSphereWidget2 (vtkInteractorEventRecorder) moves the sphere effect's centre, the
Width array changes where the sphere went and where it left, and only the effect filter, the style stage and
the mapper run again; a box, a plane, a light and a line widget (the camera effect, with
its frustum) set their effects; a pair that
does not fit is refused with a message.
    TestEffectWidgets.py FOOT_BONES.ply
"""
import math
import sys

import vtk
from vtkillustration import (vtkBoxEffect, vtkCameraEffect, vtkEffectWidgetBinding, vtkIllustrationView,
                             vtkLineDrawingMapper, vtkLineStyleFilter, vtkLitVolumeEffect,
                             vtkPlaneSweepEffect, vtkSphereEffect)
from vtkillustration.pipeline import DrawingPipeline

from drawing_window import show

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

actor, renderer, window = show(mapper, (500, 400))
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

# The effect moved otherwise (a script, an animation): the widget follows it.
sphere.SetCenter(c[0], c[1] + 0.1 * r, c[2])
sphere.SetRadius(0.2 * r)
check(math.dist(rep.GetCenter(), sphere.GetCenter()) < 1e-9 and abs(rep.GetRadius() - 0.2 * r) < 1e-9,
      "the sphere widget follows its effect moved by a script (%r)" % (rep.GetCenter(),))
updates = binding.GetNumberOfUpdates()
widget.InvokeEvent("EndInteractionEvent")  # a click that moves nothing changes nothing
check(binding.GetNumberOfUpdates() == updates and math.dist(sphere.GetCenter(), (c[0], c[1] + 0.1 * r, c[2])) < 1e-9,
      "an interaction without a move leaves the effect where the script put it")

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

# The camera effect: a line widget from the effect camera's position (point 1) to its
# focal point (point 2), and a wireframe of its view volume that follows the camera.
cam_effect, line_widget = vtkCameraEffect(), vtk.vtkLineWidget2()
eye = cam_effect.GetEffectCamera()
eye.SetPosition(c[0], c[1], c[2] + 3 * r)
eye.SetFocalPoint(c)
eye.SetViewUp(0, 1, 0)
eye.SetViewAngle(30)
cam_effect.SetAspect(2.0)
line_widget.SetInteractor(interactor)
camera_binding = vtkEffectWidgetBinding()
check(camera_binding.Bind(line_widget, cam_effect), "a line widget binds to a camera effect (%s)" %
      camera_binding.GetLastError())
line_rep = line_widget.GetRepresentation()
check(math.dist(line_rep.GetPoint1WorldPosition(), eye.GetPosition()) < 1e-9 and
      math.dist(line_rep.GetPoint2WorldPosition(), eye.GetFocalPoint()) < 1e-9,
      "the line runs from the effect camera to its focal point")
frustum = camera_binding.GetFrustumActor()
renderer.AddActor(frustum)
frustum_source = frustum.GetMapper().GetInputAlgorithm()
frustum_lines = frustum_source.GetOutput()


def frustum_far_corners():
    """The frustum's points other than its apex (the border of the view at the focal plane)."""
    frustum_source.Update()
    pts = [frustum_lines.GetPoint(i) for i in range(frustum_lines.GetNumberOfPoints())]
    return [p for p in pts if math.dist(p, eye.GetPosition()) > 1e-3 * r]


corners = frustum_far_corners()
half_h = 3 * r * math.tan(math.radians(15))
frustum_source.Update()
check(frustum_lines.GetNumberOfPoints() == 5 and frustum_lines.GetNumberOfLines() == 5 and
      all(abs(abs(p[1] - c[1]) - half_h) < 1e-6 * r and abs(abs(p[0] - c[0]) - 2 * half_h) < 1e-6 * r and
          abs(p[2] - c[2]) < 1e-6 * r for p in corners),
      "the frustum: apex at the camera, the view's border (aspect 2, 30 degrees) at the focal plane (%r)" % corners)
def t_at(point):
    """The camera effect's t at a point, prepared as the effect filter prepares it."""
    check(cam_effect.Prepare(vtk.vtkPolyData(), None) == 1, "the camera effect prepares")
    return cam_effect.ComputeT(point, (0.0, 0.0, 0.0))


# A point the effect camera sees near its border, then (after the drag) on its axis.
edge_point = (c[0] + 0.9 * 2 * half_h, c[1], c[2])
check(abs(t_at(edge_point) - 0.9) < 1e-6, "t = 0.9 near the view's border (%.4f)" %
      t_at(edge_point))
line_rep.SetPoint2WorldPosition(edge_point)
line_rep.SetPoint1WorldPosition((edge_point[0], c[1], c[2] + 3 * r))
line_widget.InvokeEvent("InteractionEvent")
check(math.dist(eye.GetFocalPoint(), edge_point) < 1e-9 and abs(eye.GetPosition()[0] - edge_point[0]) < 1e-9,
      "the effect camera follows the widget (%r, %r)" % (eye.GetPosition(), eye.GetFocalPoint()))
check(t_at(edge_point) < 1e-6 and abs(eye.GetViewAngle() - 30) < 1e-12,
      "that point is now on the camera's axis (t %.4f), the view angle kept" % t_at(edge_point))
check(all(abs(p[2] - c[2]) < 1e-6 * r for p in frustum_far_corners()) and
      abs(sum(p[0] for p in frustum_far_corners()) / 4 - edge_point[0]) < 1e-6 * r,
      "the frustum moved with the camera")
eye.SetPosition(edge_point[0], c[1], c[2] + 6 * r)  # a script (or an animation) moves the camera
check(abs(max(p[1] for p in frustum_far_corners()) - c[1] - 6 * r * math.tan(math.radians(15))) < 1e-6 * r,
      "the frustum follows the camera however it moves")
check(math.dist(line_rep.GetPoint1WorldPosition(), eye.GetPosition()) < 1e-9,
      "the line widget follows the camera moved by a script")
# The frustum's corners are where the effect's t reaches 1, however the camera frames its
# view (a horizontal view angle, an off-centre window).
eye.SetUseHorizontalViewAngle(True)
eye.SetWindowCenter(0.3, -0.2)
corners = frustum_far_corners()
check(len(corners) == 4 and all(abs(t_at(p) - 1.0) < 1e-6 for p in corners),
      "t = 1 at each corner of the frustum, horizontal view angle and off-centre window (%r)" %
      [round(t_at(p), 6) for p in corners])
eye.SetUseHorizontalViewAngle(False)
eye.SetWindowCenter(0, 0)
# Another camera given to the effect: the frustum and the widget follow it.
other_eye = vtk.vtkCamera()
other_eye.SetPosition(c[0] + 4 * r, c[1], c[2])
other_eye.SetFocalPoint(c)
other_eye.SetViewUp(0, 1, 0)
cam_effect.SetEffectCamera(other_eye)
eye = other_eye
check(math.dist(line_rep.GetPoint1WorldPosition(), other_eye.GetPosition()) < 1e-9 and
      all(abs(p[0] - c[0]) < 1e-6 * r for p in frustum_far_corners()),
      "a new effect camera: the widget and the frustum follow it")
# A line dragged along the view up leaves the camera an up (its old line of sight).
line_rep.SetPoint1WorldPosition((c[0], c[1] + 4 * r, c[2]))
line_rep.SetPoint2WorldPosition(c)
line_widget.InvokeEvent("InteractionEvent")
up = other_eye.GetViewUp()
check(math.dist(other_eye.GetPosition(), (c[0], c[1] + 4 * r, c[2])) < 1e-9 and abs(math.hypot(*up) - 1) < 1e-9 and
      abs(sum(a * b for a, b in zip(up, other_eye.GetDirectionOfProjection()))) < 1e-9,
      "a camera dragged to look along its view up keeps a valid up (%r)" % (up,))
frustum_source.Update()
check(cam_effect.Prepare(vtk.vtkPolyData(), None) == 1 and frustum_lines.GetNumberOfLines() == 5,
      "and the effect still prepares, its frustum drawn")
cam_effect.UseClippingRangeOn()
eye.SetClippingRange(r, 2 * r)
frustum_source.Update()
check(frustum_lines.GetNumberOfPoints() == 9 and frustum_lines.GetNumberOfLines() == 6,
      "with the clipping range: the near and far borders and the apex's four edges")
window.Render()
camera_binding.Unbind()
frustum_source.Update()
check(frustum_lines.GetNumberOfPoints() == 0, "unbound: no frustum")

wrong = vtkEffectWidgetBinding()
check(not wrong.Bind(vtk.vtkSphereWidget2(), box) and "cannot place" in wrong.GetLastError(),
      "a sphere widget cannot place a box effect (%s)" % wrong.GetLastError())
binding.Unbind()
check(binding.GetWidget() is None, "unbound")

if failures:
    print("TestEffectWidgets: %d failure(s)" % len(failures))
    sys.exit(1)
print("TestEffectWidgets: ok")
