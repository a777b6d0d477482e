#!/usr/bin/env python3
"""The effect animator (paper 000, section 5): the shaded model with the effects' widgets
on the left, its live line drawing on the right, one camera for both.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/effect_animator.py \\
        MESH... [--scene scene.json] [--out PREFIX] [--replay EVENTS] [--screenshot FILE.png]

Keys (listed in the window):
  1 2 3 4 5 add a sphere, box, plane-sweep, lit-volume or camera effect (with its widget: a
            line from the effect camera to its focal point, and its view frustum)
  Tab       select the next effect           x   delete the selected effect
  b         the group's blend function       a   the selected effect's attribute
  h         how hidden lines are drawn       y   the line style
  n         select the next node of the selected effect's f_P
  p         add a node to f_P after the selected one    m   remove the selected node
  k         keyframe the selected effect (placement, weight, f_P) at the current frame
  [ ]       previous / next frame (also the frame slider)
  l         labels on / off (the drawing's, as saved)
  w         save PREFIX.svg (the drawing shown) and PREFIX.json (the scene document:
            effects, styles, view, keyframes), which `illustrate render MESH --effects
            PREFIX.json` and `illustrate animate` draw again
The sliders at the bottom left set the selected effect's weight, the selected f_P node's t
(between its neighbours; the end nodes stay at 0 and 1) and value, and the frame.

--replay plays a vtkInteractorEventRecorder log (tests record key presses and drags),
off screen; --screenshot writes the window after it (without --replay: the window as it
opens, drawn once off screen). In a log, keys are named by their X key symbols:
"KeyPressEvent 300 320 0 93 1 bracketright" presses ].
"""
import argparse
import os
import sys

import vtk
from vtkillustration import (vtkBoxEffect, vtkCameraEffect, vtkEffectWidgetBinding, vtkIllustrationAnimation,
                             vtkIllustrationMeshReader, vtkIllustrationSceneReader,
                             vtkIllustrationSceneWriter, vtkIllustrationView, vtkIllustrativeEffectGroup,
                             vtkKeyframeTrack, vtkLineDrawingExporter, vtkLineDrawingMapper, vtkLineStyle,
                             vtkLineStyleFilter, vtkLitVolumeEffect, vtkPlaneSweepEffect, vtkSphereEffect)
from vtkillustration.pipeline import DrawingPipeline, TwoViews

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("meshes", nargs="+")
parser.add_argument("--scene", help="a scene document to start from (effects, styles, view)")
parser.add_argument("--out", default="animator", help="prefix of what w saves (default: animator)")
parser.add_argument("--replay", help="a vtkInteractorEventRecorder log to play, off screen")
parser.add_argument("--screenshot", help="write the window to this PNG (after --replay)")
args = parser.parse_args()
if args.replay and not os.path.isfile(args.replay):
    raise SystemExit("%s: no such event log" % args.replay)

meshes = vtkIllustrationMeshReader()
for m in args.meshes:
    meshes.AddFileName(m)
meshes.Update()
if meshes.GetLastError():
    raise SystemExit("%s: %s" % (meshes.GetErrorFileName(), meshes.GetLastError()))
bounds = [0.0] * 6
meshes.GetOutput().GetBounds(bounds)
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
middle = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]

# ---- The drawing's pipeline: the effects are a group the keys add to.
view = vtkIllustrationView()
group = vtkIllustrativeEffectGroup()
group.SetName("effects")
pipeline = DrawingPipeline(meshes.GetOutputPort(), view, effect=group)
effects, strokes = pipeline.effects, pipeline.strokes
animation = vtkIllustrationAnimation()
animation.SetFrameRate(12)
animation.SetEndTime(2)

# The drawing's file writer: its label settings are those the window shows (l), the
# exporter writes and the scene document keeps.
exporter = vtkLineDrawingExporter()
labels = exporter.GetWriter()
if args.scene:
    reader = vtkIllustrationSceneReader()
    reader.SetFileName(args.scene)
    reader.SetEffectFilter(effects)
    reader.SetStyleFilter(strokes)
    reader.SetView(view)
    reader.SetAnimation(animation)
    reader.SetDrawingWriter(labels)
    if not reader.Read():
        raise SystemExit("%s: %s" % (args.scene, reader.GetLastError()))
    if not isinstance(effects.GetEffect(), vtkIllustrativeEffectGroup):
        group.AddEffect(effects.GetEffect())  # the document's one effect, in the group
        effects.SetEffect(group)
    else:
        group = effects.GetEffect()

mapper = vtkLineDrawingMapper()
mapper.SetInputConnection(strokes.GetOutputPort())
mapper.SetView(view)
mapper.SetLabelSettings(labels)

# ---- The window: shaded model and widgets on the left, the drawing on the right.
views = TwoViews(meshes.GetOutputPort(), mapper, (1200, 640), "effect animator")
left, right, window = views.left, views.right, views.window
if args.scene and reader.GetHasCamera():
    left.GetActiveCamera().DeepCopy(view.GetCamera())
if args.replay or args.screenshot:
    window.SetOffScreenRendering(1)
interactor = vtk.vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())
help_text = vtk.vtkTextActor()
help_text.GetTextProperty().SetFontSize(13)
help_text.GetTextProperty().SetColor(0.1, 0.1, 0.15)
help_text.SetPosition(8, 8)
left.AddActor2D(help_text)

# ---- The effects, their widgets and the state the keys change.
ATTRIBUTES = [("Width",), ("Saturation",), ("Width", "Saturation")]
HIDDEN = [("dashed", vtkLineStyleFilter.HIDDEN_DASHED), ("faint", vtkLineStyleFilter.HIDDEN_FAINT),
          ("dashed, faint", vtkLineStyleFilter.HIDDEN_DASHED_FAINT), ("omitted", vtkLineStyleFilter.HIDDEN_OMIT)]
STYLES = vtkLineStyle.GetNamedStyles().split(", ")
state = {"selected": -1, "node": -1, "hidden": 0, "style": -1, "frame": 0, "saved": ""}
entries = []  # [effect, widget, binding]
counter = {}


def make_widget(effect):
    widget = (vtk.vtkSphereWidget2() if isinstance(effect, vtkSphereEffect)
              else vtk.vtkBoxWidget2() if isinstance(effect, vtkBoxEffect)
              else vtk.vtkImplicitPlaneWidget2() if isinstance(effect, vtkPlaneSweepEffect)
              else vtk.vtkLightWidget() if isinstance(effect, vtkLitVolumeEffect)
              else vtk.vtkLineWidget2() if isinstance(effect, vtkCameraEffect) else None)
    if widget is None:
        return None, None
    widget.SetInteractor(interactor)
    widget.SetCurrentRenderer(left)
    binding = vtkEffectWidgetBinding()
    binding.Bind(widget, effect)
    if isinstance(widget, vtk.vtkSphereWidget2):
        widget.GetRepresentation().SetRepresentationToWireframe()
    if isinstance(effect, vtkCameraEffect):
        left.AddActor(binding.GetFrustumActor())  # what the effect camera sees
        left.ResetCameraClippingRange()  # the frustum and the effect camera's handle too
    widget.On()
    return widget, binding


def add(effect, kind):
    counter[kind] = counter.get(kind, 0) + 1
    effect.SetName("%s%d" % (kind, counter[kind]))
    group.AddEffect(effect)
    widget, binding = make_widget(effect)
    entries.append([effect, widget, binding])
    state["selected"] = len(entries) - 1
    state["node"] = -1


for i in range(group.GetNumberOfEffects()):  # a document's effects get widgets too
    e = group.GetEffect(i)
    w, b = make_widget(e)
    entries.append([e, w, b])
state["selected"] = 0 if entries else -1  # a document's first effect, ready for the keys


def new_effect(kind):
    r = 0.25 * size
    if kind == "sphere":
        e = vtkSphereEffect()
        e.SetCenter(middle)
        e.SetRadius(r)
    elif kind == "box":
        e = vtkBoxEffect()
        e.SetBounds(middle[0] - r, middle[0] + r, middle[1] - r, middle[1] + r, middle[2] - r, middle[2] + r)
    elif kind == "plane":
        e = vtkPlaneSweepEffect()
        e.SetOrigin(middle)
        e.SetDirection(1, 0, 0)
    elif kind == "camera":
        e = vtkCameraEffect()
        eye = e.GetEffectCamera()
        eye.SetFocalPoint(middle)
        eye.SetPosition(middle[0] + 0.35 * size, middle[1] + 0.25 * size, middle[2] + 0.9 * size)
        eye.SetViewUp(0, 1, 0)
        eye.SetViewAngle(30)
    else:
        e = vtkLitVolumeEffect()
        e.GetLight().SetPosition(middle[0], middle[1] + 2 * size, middle[2])
        e.GetLight().SetFocalPoint(middle)
        e.GetLight().SetPositional(True)
        e.GetLight().SetConeAngle(30)
    add(e, kind)


def selected():
    return entries[state["selected"]] if 0 <= state["selected"] < len(entries) else None


def keyframe():
    """Keys for the selected effect's placement at the current frame's time."""
    entry = selected()
    if not entry:
        return
    e = entry[0]
    t = animation.GetStartTime() + state["frame"] / animation.GetFrameRate()
    values = ({"center": e.GetCenter(), "radius": (e.GetRadius(),)} if isinstance(e, vtkSphereEffect)
              else {"bounds": e.GetBounds()} if isinstance(e, vtkBoxEffect)
              else {"origin": e.GetOrigin(), "direction": e.GetDirection()} if isinstance(e, vtkPlaneSweepEffect)
              else {"position": e.GetEffectCamera().GetPosition(), "focal_point": e.GetEffectCamera().GetFocalPoint(),
                    "view_up": e.GetEffectCamera().GetViewUp()} if isinstance(e, vtkCameraEffect)
              else {"weight": (e.GetWeight(),)})
    f = e.GetTransferFunction()
    node = [0.0] * 4
    for i in range(f.GetSize() if f is not None else 0):  # f_P's nodes, each [t, value]
        f.GetNodeValue(i, node)
        values["fP[%d]" % i] = (node[0], node[1])
    for key, value in values.items():
        target = "effects.%s.%s" % (e.GetName(), key)
        track = animation.FindTrack(target)
        if track is None:
            track = vtkKeyframeTrack()
            track.SetTarget(target)
            track.SetNumberOfComponents(len(value))
            animation.AddTrack(track)
        track.AddKey(t, list(value))


def fp_nodes_changed(e, at, inserted):
    """Node `at` of e's f_P was inserted (or removed): its fP tracks follow their nodes."""
    prefix = "effects.%s.fP[" % e.GetName()
    kept = []
    for i in range(animation.GetNumberOfTracks()):
        track = animation.GetTrack(i)
        target = track.GetTarget()
        if target.startswith(prefix):
            index = int(target[len(prefix):-1])
            if not inserted and index == at:
                continue  # the removed node's keys go with it
            if index >= at:
                track.SetTarget("%s%d]" % (prefix, index + (1 if inserted else -1)))
        kept.append(track)
    animation.RemoveAllTracks()
    for track in kept:
        animation.AddTrack(track)


def go_to(frame):
    state["frame"] = max(0, min(animation.GetNumberOfFrames() - 1, frame))
    if animation.GetNumberOfTracks():
        animation.SetEffectFilter(effects)
        animation.SetStyleFilter(strokes)
        animation.SetFrame(state["frame"])  # the widgets follow their effects
    frame_slider.GetRepresentation().SetValue(state["frame"])


def save():
    exporter.SetRenderWindow(window)
    exporter.SetActiveRenderer(right)
    exporter.SetFileName(args.out + ".svg")
    exporter.Write()
    writer = vtkIllustrationSceneWriter()
    writer.SetEffectFilter(effects)
    writer.SetStyleFilter(strokes)
    writer.SetView(view)
    writer.SetDrawingWriter(labels)
    if animation.GetNumberOfTracks():
        writer.SetAnimation(animation)
    writer.SetFileName(args.out + ".json")
    ok = writer.Write()
    state["saved"] = (args.out + ".svg, .json") if ok and not exporter.GetLastError() else (
        "not saved: " + (writer.GetLastError() or exporter.GetLastError()))
    print(state["saved"])


def fp_text(effect):
    f = effect.GetTransferFunction()
    if f is None or f.GetSize() == 0:
        return "t"
    node = [0.0] * 4
    values = []
    chosen = selected_node(f)
    for i in range(f.GetSize()):
        f.GetNodeValue(i, node)
        values.append(("*%.2f:%.2f" if i == chosen else "%.2f:%.2f") % (node[0], node[1]))
    return " ".join(values)


def show_state():
    entry = selected()
    lines_ = ["1 sphere  2 box  3 plane sweep  4 lit volume  5 camera   Tab select  x delete",
              "b blend  a attribute  h hidden lines  y style  l labels  k keyframe  brackets: frame  w save",
              "f_P: n next node  p add a node  m remove the node (sliders: its t and value)",
              "blend: %s   hidden: %s   style: %s   labels: %s   frame %d of %d   keyframed tracks: %d" % (
                  vtkIllustrativeEffectGroup.GetBlendFunctionName(group.GetBlendFunction()),
                  HIDDEN[state["hidden"]][0], STYLES[state["style"]] if state["style"] >= 0 else "plain",
                  "on" if labels.GetLabels() else "off",
                  state["frame"], animation.GetNumberOfFrames() - 1, animation.GetNumberOfTracks()),
              "selected: %s" % ("%s (%s, weight %.2f, f_P %s)" % (entry[0].GetName(), ", ".join(
                  entry[0].GetAttributeName(i) for i in range(entry[0].GetNumberOfAttributes())),
                  entry[0].GetWeight(), fp_text(entry[0])) if entry else "none")]
    if state["saved"]:
        lines_.append(state["saved"])
    help_text.SetInput("\n".join(lines_))


def on_key(obj, _):
    key = obj.GetKeySym()
    kinds = {"1": "sphere", "2": "box", "3": "plane", "4": "light", "5": "camera"}
    if key in kinds:
        new_effect(kinds[key])
    elif key == "Tab" and entries:
        state["selected"] = (state["selected"] + 1) % len(entries)
        state["node"] = -1
    elif key == "n" and selected():
        f = explicit_fp()
        state["node"] = (selected_node(f) + 1) % f.GetSize()
    elif key == "p" and selected():
        f = explicit_fp()
        i = selected_node(f)
        i = min(i, f.GetSize() - 2)  # after the last node: before it instead
        a, b = [0.0] * 4, [0.0] * 4
        f.GetNodeValue(i, a)
        f.GetNodeValue(i + 1, b)
        t = 0.5 * (a[0] + b[0])
        f.AddPoint(t, f.GetValue(t))
        fp_nodes_changed(selected()[0], i + 1, True)
        state["node"] = i + 1
        selected()[0].Modified()
    elif key == "m" and selected():
        f = explicit_fp()
        i = selected_node(f)
        if 0 < i < f.GetSize() - 1:  # the end nodes stay
            f.RemovePointByIndex(i)
            fp_nodes_changed(selected()[0], i, False)
            state["node"] = i - 1
            selected()[0].Modified()
    elif key == "l":
        labels.SetLabels(not labels.GetLabels())
    elif key == "x" and selected():
        e, w, b = entries.pop(state["selected"])
        if w:
            w.Off()
        if b:
            if isinstance(e, vtkCameraEffect):  # only a camera effect's was made and shown
                left.RemoveActor(b.GetFrustumActor())
            b.Unbind()
        group.RemoveAllEffects()
        for entry in entries:
            group.AddEffect(entry[0])
        state["selected"] = min(state["selected"], len(entries) - 1)
    elif key == "b":
        group.SetBlendFunction((group.GetBlendFunction() + 1) % (vtkIllustrativeEffectGroup.REPLACE + 1))
    elif key == "a" and selected():
        e = selected()[0]
        now = tuple(e.GetAttributeName(i) for i in range(e.GetNumberOfAttributes()))
        nxt = ATTRIBUTES[(ATTRIBUTES.index(now) + 1) % len(ATTRIBUTES)] if now in ATTRIBUTES else ATTRIBUTES[0]
        e.SetAttribute(nxt[0])
        for name in nxt[1:]:
            e.AddAttribute(name)
        e.Modified()
    elif key == "h":
        state["hidden"] = (state["hidden"] + 1) % len(HIDDEN)
        strokes.SetHiddenLineMode(HIDDEN[state["hidden"]][1])
    elif key == "y":
        state["style"] = (state["style"] + 1) % len(STYLES)
        strokes.SetDefaultStyle(vtkLineStyle.NewNamedStyle(STYLES[state["style"]]))
    elif key == "k":
        keyframe()
    elif key in ("bracketleft", "bracketright"):
        go_to(state["frame"] + (1 if key == "bracketright" else -1))
    elif key == "w":
        save()
    else:
        return
    show_fp_sliders()
    show_state()
    window.Render()


def slider(title, lo, hi, value, x0, x1, y, renderer, callback):
    rep = vtk.vtkSliderRepresentation2D()
    rep.SetMinimumValue(lo)
    rep.SetMaximumValue(hi)
    rep.SetValue(value)
    rep.SetTitleText(title)
    rep.GetPoint1Coordinate().SetCoordinateSystemToNormalizedViewport()
    rep.GetPoint1Coordinate().SetValue(x0, y)
    rep.GetPoint2Coordinate().SetCoordinateSystemToNormalizedViewport()
    rep.GetPoint2Coordinate().SetValue(x1, y)
    for prop in (rep.GetSliderProperty(), rep.GetTubeProperty(), rep.GetCapProperty(),
                 rep.GetTitleProperty(), rep.GetLabelProperty()):
        prop.SetColor(0.15, 0.2, 0.35)  # dark: seen on the white drawing and the grey model
    rep.SetSliderLength(0.02)
    rep.SetTitleHeight(0.02)
    rep.SetLabelHeight(0.02)
    w = vtk.vtkSliderWidget()
    w.SetInteractor(interactor)
    w.SetDefaultRenderer(renderer)
    w.SetCurrentRenderer(renderer)
    w.SetRepresentation(rep)
    w.SetAnimationModeToJump()
    w.AddObserver("InteractionEvent", lambda o, e: callback(o.GetRepresentation().GetValue()))
    w.On()
    return w


def set_weight(value):
    if selected():
        selected()[0].SetWeight(value)
        show_state()


def explicit_fp():
    """The selected effect's f_P, made explicit (none is the identity) to change it."""
    e = selected()[0]
    f = e.GetTransferFunction()
    if f is None or f.GetSize() < 2:
        f = vtk.vtkPiecewiseFunction()
        f.AddPoint(0, 0)
        f.AddPoint(1, 1)
        e.SetTransferFunction(f)
    return f


def selected_node(f):
    """The selected node of f (the last one until another is chosen)."""
    n = f.GetSize() if f is not None else 0
    return n - 1 if not 0 <= state["node"] < n else state["node"]


def set_fp(what, value):
    """The selected f_P node's t (what 0; kept between its neighbours, the end nodes at 0
    and 1) or value (what 1)."""
    if not selected():
        return
    f = explicit_fp()
    i = selected_node(f)
    node = [0.0] * 4
    f.GetNodeValue(i, node)
    if what == 1:
        node[1] = value
    elif 0 < i < f.GetSize() - 1:
        lo, hi = [0.0] * 4, [0.0] * 4
        f.GetNodeValue(i - 1, lo)
        f.GetNodeValue(i + 1, hi)
        gap = 1e-3 * (hi[0] - lo[0])
        node[0] = min(max(value, lo[0] + gap), hi[0] - gap)
    f.SetNodeValue(i, node)
    selected()[0].Modified()
    show_state()


def show_fp_sliders():
    """The f_P sliders at the selected node."""
    if not selected():
        return
    f = selected()[0].GetTransferFunction()
    node = [0.0, 0.0, 0.5, 0.0]
    if f is not None and f.GetSize():
        f.GetNodeValue(selected_node(f), node)
    else:
        node[:2] = [1.0, 1.0]  # the identity's last node
    for k in (0, 1):
        fp_sliders[k].GetRepresentation().SetValue(node[k])


weight_slider = slider("weight", 0, 1, 1, 0.1, 0.45, 0.19, left, set_weight)
fp_sliders = [slider("f_P node " + ("t", "value")[k], 0, 1, 1.0, 0.1 + 0.45 * k, 0.45 + 0.45 * k, 0.33, left,
                     lambda v, k=k: set_fp(k, v)) for k in (0, 1)]
frame_slider = slider("frame", 0, animation.GetNumberOfFrames() - 1, 0, 0.55, 0.9, 0.19, left,
                      lambda v: (go_to(int(round(v))), show_state()))
interactor.AddObserver("KeyPressEvent", on_key)
show_state()
interactor.Initialize()
window.Render()

if args.replay or args.screenshot:
    if args.replay:
        recorder = vtk.vtkInteractorEventRecorder()
        recorder.SetInteractor(interactor)
        recorder.SetFileName(args.replay)
        recorder.Play()
        window.Render()
    if args.screenshot:
        views.screenshot(args.screenshot)
    sys.exit(0)
interactor.Start()
