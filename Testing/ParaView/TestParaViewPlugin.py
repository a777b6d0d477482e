"""The Illustration plug-in in pvbatch (run under Xvfb: ParaView's render view needs X).

    pvbatch TestParaViewPlugin.py PLUGIN.so FOOT_BONES.ply OUT_DIR [ILLUSTRATE]

- the chain of plug-in proxies, framed by a ParaView render view, draws the foot; with
  the `illustrate` command of the VTK configuration given, its SVG is byte-identical to
  the command's drawing of the same mesh, camera and size;
- a camera move re-executes the view's stages and not the scene surface;
- an effect parameter keyframed in ParaView's animation scene drives the drawing: the
  sphere effect's Radius, animated from small to large, widens more lines at each frame;
- an effect group blends two effects; a line style changes the strokes; ParaView's
  SaveData reaches the writer (PDF, PNG);
- a writer that cannot write says so and leaves no file behind.
"""
import json
import os
import re
import subprocess
import sys

from paraview import servermanager
from paraview.simple import (CompositeKeyFrame, CreateRenderView, GetAnimationScene,
                             GetAnimationTrack, GroupDatasets, LoadPlugin, PLYReader,
                             ResetCamera, SaveData, Show, Sphere)

plugin, mesh, out_dir = sys.argv[1:4]
illustrate = sys.argv[4] if len(sys.argv) > 4 else None
os.makedirs(out_dir, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
import illustration  # noqa: E402 (the plug-in's Python module, importable once loaded)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("CHECK failed:", what)


def fetch(proxy):
    """The proxy's output on this (builtin) process."""
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def point_range(data, name):
    array = data.GetPointData().GetArray(name)
    return array.GetRange() if array is not None else None


# The mesh, named as the illustrate command names it (after the file), and a render view
# that frames it.
stem = os.path.splitext(os.path.basename(mesh))[0]
reader = PLYReader(registrationName=stem, FileNames=[mesh])
scene = GroupDatasets(Input=[reader])
render_view = CreateRenderView()
render_view.ViewSize = [800, 600]
Show(reader, render_view)
render_view.CameraPosition = [1, 1, 1]
render_view.CameraFocalPoint = [0, 0, 0]
render_view.CameraViewUp = [0, 0, 1]
ResetCamera(render_view)

drawing = illustration.LineDrawing(scene, hidden="Dashed")
illustration.FollowRenderView(drawing.view, render_view)
check(list(drawing.view.ImageSize) == [800, 600], "the view takes the render view's size")
for name, stage in drawing.stages[1:]:
    if stage.GetProperty("View") is not None:
        check(stage.View.SMProxy is drawing.view.SMProxy, "%s shares the view" % name)

svg = os.path.join(out_dir, "foot.svg")
drawing.write(svg)
check(os.path.isfile(svg), "the writer wrote the SVG")
text = open(svg).read() if os.path.isfile(svg) else ""
check('inkscape:label="%s"' % stem in text, "the object is named after its block")
check(text.count("<path") > 300, "the drawing has its strokes (%d paths)" % text.count("<path"))
check('%s hidden"' % stem in text, "hidden lines are drawn (dashed)")
strokes = fetch(drawing.strokes)
check(strokes.GetNumberOfCells() > 300, "strokes: %d" % strokes.GetNumberOfCells())

if illustrate:
    camera_file = os.path.join(out_dir, "camera.json")
    with open(camera_file, "w") as f:
        json.dump(illustration.CameraDocument(drawing.view), f)
    reference = os.path.join(out_dir, "foot_cli.svg")
    subprocess.run([illustrate, "render", mesh, "--camera", camera_file, "--size", "800x600",
                    "--hidden", "dashed", "-o", reference, "--quiet"], check=True)
    check(open(reference).read() == text,
          "the plug-in's SVG is byte-identical to the illustrate command's")

# A camera move re-executes the stages of the view, not the scene surface.
runs = {"surface": 0, "lines": 0, "strokes": 0}


def counter(key):
    def count(*_):
        runs[key] += 1
    return count


drawing.surface.GetClientSideObject().AddObserver("EndEvent", counter("surface"))
drawing.lines.GetClientSideObject().AddObserver("EndEvent", counter("lines"))
drawing.strokes.GetClientSideObject().AddObserver("EndEvent", counter("strokes"))
before = strokes.GetPoints().GetPoint(0)
drawing.view.Camera.Position = [1.2 * x for x in drawing.view.Camera.Position]
after_move = fetch(drawing.strokes)
check(runs == {"surface": 0, "lines": 1, "strokes": 1}, "a camera move re-executes %s" % runs)
check(after_move.GetPoints().GetPoint(0) != before, "the strokes follow the camera")
drawing.strokes.UpdatePipeline()
check(runs["strokes"] == 1, "an update without a change executes nothing")

# LinkRenderView: the drawing view follows every move of the render view's camera.
tag = illustration.LinkRenderView(drawing.view, render_view)
render_view.CameraPosition = [2 * x for x in render_view.CameraPosition]
check(list(drawing.view.Camera.Position) == list(render_view.GetActiveCamera().GetPosition()),
      "a linked drawing view follows the render view's camera")
illustration.UnlinkRenderView(render_view, tag)
render_view.CameraPosition = [0.5 * x for x in render_view.CameraPosition]
check(list(drawing.view.Camera.Position) != list(render_view.GetActiveCamera().GetPosition()),
      "an unlinked one does not")
illustration.FollowRenderView(drawing.view, render_view)

# A sphere effect whose Radius is keyframed in ParaView's animation scene.
bounds = reader.GetDataInformation().GetBounds()
center = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
sphere = illustration.Effect("SphereEffect", Center=center, Radius=0.05 * size)
sphere.TransferFunction.Points = [0, 1, 0.5, 0, 1, 0, 0.5, 0]  # f_P(t) = 1 - t: wide inside
effected = illustration.LineDrawing(scene, effect=sphere, attribute_ranges={"Width": (0.5, 4)},
                                    view=drawing.view)
animation = GetAnimationScene()
animation.PlayMode = "Sequence"
animation.StartTime, animation.EndTime, animation.NumberOfFrames = 0, 1, 3
track = GetAnimationTrack("Radius", proxy=sphere)
track.KeyFrames = [CompositeKeyFrame(KeyTime=0, KeyValues=[0.05 * size]),
                   CompositeKeyFrame(KeyTime=1, KeyValues=[0.8 * size])]
wide = []
for frame, time in enumerate((0.0, 0.5, 1.0)):
    animation.AnimationTime = time
    check(abs(sphere.Radius - (0.05 + 0.75 * time) * size) < 1e-9 * size,
          "frame %d: the keyframed Radius is %g" % (frame, sphere.Radius))
    lines = fetch(effected.effects)
    widths = lines.GetPointData().GetArray("Width")
    check(widths is not None, "frame %d: the effect writes Width" % frame)
    if widths is None:
        break
    lo, hi = widths.GetRange()
    check(lo >= 0.5 - 1e-9 and hi <= 4 + 1e-9, "frame %d: Width within [0.5, 4]: %g %g" % (frame, lo, hi))
    wide.append(sum(1 for i in range(widths.GetNumberOfTuples()) if widths.GetValue(i) > 2.0))
check(len(wide) == 3 and wide[0] < wide[1] < wide[2],
      "a growing sphere widens more line points: %s" % wide)
effected.write(os.path.join(out_dir, "foot_sphere.svg"))

# An effect group: the max of a sphere and a plane sweep drives Width.
sweep = illustration.Effect("PlaneSweepEffect", Origin=[center[0], center[1], bounds[4]],
                            Direction=[0, 0, 1])
group = illustration.Effect("EffectGroup", BlendFunction="Max", Effects=[sphere, sweep])
effected.effects.Effect = group
grouped = point_range(fetch(effected.effects), "Width")
check(grouped is not None and grouped[1] > grouped[0], "the group drives Width: %s" % (grouped,))

# A sphere on Color through a colour map from blue (influence 0) to red (1): the lines
# run between the two (red beyond the sphere, where f_P(t) = t is 1).
colored = illustration.LineDrawing(
    scene, effect=illustration.Effect("SphereEffect", Center=center, Radius=0.4 * size,
                                      Attribute="Color"),
    colors=[0, 0, 0, 1, 1, 1, 0, 0], view=drawing.view)
rgb = fetch(colored.effects).GetPointData().GetArray("Color")
check(rgb is not None and rgb.GetNumberOfComponents() == 3, "the colour map writes Color")
if rgb is not None:
    reds = [rgb.GetComponent(i, 0) for i in range(rgb.GetNumberOfTuples())]
    blues = [rgb.GetComponent(i, 2) for i in range(rgb.GetNumberOfTuples())]
    greens = [rgb.GetComponent(i, 1) for i in range(rgb.GetNumberOfTuples())]
    check(min(reds) < 0.2 and max(reds) > 0.99 and max(blues) > 0.8 and max(greens) < 1e-6 and
          all(abs(r + b - 1) < 1e-3 for r, b in zip(reds, blues)),
          "Color runs from blue to red on the map's line: red %.2f-%.2f, blue up to %.2f"
          % (min(reds), max(reds), max(blues)))
colored_svg = os.path.join(out_dir, "foot_colored.svg")
colored.write(colored_svg)
strokes_rgb = set(re.findall(r'stroke="(#[0-9a-f]{6})"', open(colored_svg).read()))
check("#ff0000" in strokes_rgb and len(strokes_rgb) > 10,
      "the SVG's strokes take the map's colours: %d of them, red among them" % len(strokes_rgb))
try:
    illustration.ColorMap([0, 1, 0])
    check(False, "a colour map of three numbers is refused")
except ValueError as e:
    check("at least two points" in str(e), "a colour map of three numbers is refused: %s" % e)

# An effect's Scope: a sphere over both objects of a foot + ball scene, scoped to the
# ball, widens the ball's lines only; a scope naming no object of the scene is an error.
ball = Sphere(registrationName="ball", Center=center, Radius=0.3 * size,
              ThetaResolution=24, PhiResolution=12)
pair = GroupDatasets(Input=[reader, ball])
pair.UpdatePipeline()
scoped = illustration.LineDrawing(
    pair, effect=illustration.Effect("SphereEffect", Center=center, Radius=0.5 * size,
                                     Scope=["ball"]),
    attribute_ranges={"Width": (0.5, 4)}, view=drawing.view)
lines = fetch(scoped.effects)
widths, objects = (lines.GetPointData().GetArray(n) for n in ("Width", "ObjectId"))
names = lines.GetFieldData().GetAbstractArray("ObjectNames")
if widths is not None and objects is not None and names is not None:
    by_object = {}
    for i in range(widths.GetNumberOfTuples()):
        name = names.GetValue(int(objects.GetValue(i)))
        by_object.setdefault(name, []).append(widths.GetValue(i))
    check(set(by_object) == {stem, "ball"} and max(by_object[stem]) == 0.5 and
          max(by_object["ball"]) > 2.0,
          "a scope on the ball widens its lines only: %s" %
          {k: (min(v), max(v)) for k, v in by_object.items()})
else:
    check(False, "the scoped effect writes Width, with ObjectId and ObjectNames")
# Per-object widths and colours on the strokes: the ball's strokes red and twice as wide.
scoped.strokes.ObjectWidths = ["ball", "2"]
scoped.strokes.ObjectColors = ["ball", "1", "0", "0"]
strokes = fetch(scoped.strokes)
sw, so = (strokes.GetPointData().GetArray(n) for n in ("Width", "ObjectId"))
sc = strokes.GetPointData().GetArray("Color") or strokes.GetCellData().GetArray("Color")
ball_id = [names.GetValue(i) for i in range(names.GetNumberOfValues())].index("ball")
check(sw is not None and so is not None and sc is not None, "the strokes have Width, ObjectId, Color")
if sw is not None and so is not None and sc is not None and sc.GetNumberOfTuples() == sw.GetNumberOfTuples():
    ball_red = all(sc.GetComponent(i, 0) > 0.99 and sc.GetComponent(i, 1) < 0.01
                   for i in range(sc.GetNumberOfTuples()) if int(so.GetValue(i)) == ball_id)
    foot_black = all(sc.GetComponent(i, 0) < 0.01
                     for i in range(sc.GetNumberOfTuples()) if int(so.GetValue(i)) != ball_id)
    check(ball_red and foot_black, "ObjectColors: the ball's strokes red, the foot's black")
# Labels from the writer's properties: only the ball, with a text of its own, on the left.
labelled = os.path.join(out_dir, "foot_ball_labels.svg")
scoped.write(labelled, Labels=1, LabelObjects=["ball"], ObjectLabelTexts=["ball", "A red ball"],
             LabelFontSize=15, LabelSide="Left")
texts = re.findall(r"<text[^>]*>([^<]*)</text>", open(labelled).read())
sizes = re.findall(r'<text[^>]*font-size="([\d.]+)', open(labelled).read())
xs = [float(x) for x in re.findall(r'<text[^>]*\bx="([-\d.]+)"', open(labelled).read())]
check(texts == ["A red ball"] and sizes == ["15"] and xs and xs[0] < 400,
      "the writer labels the ball alone, with its text, 15 px, on the left: %s %s %s"
      % (texts, sizes, xs))
# Hidden lines of the ball alone drawn dashed (the stage omits hidden lines).
scoped.strokes.ObjectHiddenLineModes = ["ball", "1"]
hidden_svg = os.path.join(out_dir, "foot_ball_hidden.svg")
scoped.write(hidden_svg)
layers = re.findall(r'inkscape:label="([^"]*)"', open(hidden_svg).read())
check("ball hidden" in layers and (stem + " hidden") not in layers,
      "ObjectHiddenLineModes: the ball's hidden lines drawn, the foot's omitted: %s" % layers)
scoped.strokes.ObjectHiddenLineModes = []
scoped.strokes.ObjectWidths = []
check(scoped.strokes.ObjectColors[0] == "ball", "clearing ObjectWidths keeps ObjectColors")
# A list that is not whole entries of the right kinds is refused, not dropped silently.
for bad, why in ((["ball", "1", "0"], "not whole entries"), (["ball", "red", "0", "0"],
                                                               "not a number")):
    try:
        scoped.strokes.ObjectColors = bad
        check(False, "ObjectColors %s is refused" % bad)
    except illustration.ListError as e:
        check(why in str(e) and len(scoped.strokes.ObjectColors) == 0,
              "ObjectColors %s is refused and cleared: %s" % (bad, e))
try:
    scoped.strokes.ObjectHiddenLineModes = ["ball", "7"]
    check(False, "a hidden-line mode of 7 is refused")
except illustration.ListError as e:
    check("mode" in str(e), "a hidden-line mode of 7 is refused: %s" % e)
scoped.strokes.ObjectColors = ["ball", "1", "0", "0"]
scoped.effects.Effect.Scope = ["no such object"]
try:
    scoped.write(os.path.join(out_dir, "foot_ball_bad_scope.svg"))
    check(False, "writing with a scope naming no object raises")
except RuntimeError as e:
    check("no such object" in str(e), "writing with a scope naming no object raises: %s" % e)
check(not os.path.exists(os.path.join(out_dir, "foot_ball_bad_scope.svg")),
      "and leaves no (empty) drawing behind")
check(fetch(scoped.effects).GetNumberOfPoints() == 0,
      "a scope naming no object of the scene passes no lines on")

# A group cannot hold itself, directly or through another group: refused with a message
# (ParaView's proxy layer recursed until it crashed), the rest of the hierarchy kept.
inner = illustration.Effect("EffectGroup", Effects=[sweep])
outer = illustration.Effect("EffectGroup", Effects=[inner, sphere])
for what, change in (("itself", lambda: outer.Effects.append(outer)),
                     ("a cycle through two groups", lambda: setattr(inner, "Effects", [outer]))):
    try:
        change()
        check(False, "a group holding %s is refused" % what)
    except illustration.EffectCycleError as e:
        check("cycle" in str(e), "a group holding %s is refused: %s" % (what, e))
check([p.GetXMLName() for p in outer.Effects] == ["EffectGroup", "SphereEffect"],
      "the refused group keeps its other effects")
effected.effects.Effect = outer
check(point_range(fetch(effected.effects), "Width") is not None, "the group still draws")
effected.effects.Effect = group

# A line style: two strokes per line, and ParaView's SaveData reaches the writer.
plain_cells = fetch(effected.strokes).GetNumberOfCells()
effected.strokes.DefaultStyle = illustration.Style(NumberOfStrokes=2, Width=1.0)
styled_cells = fetch(effected.strokes).GetNumberOfCells()
check(styled_cells > plain_cells, "two strokes per line: %d -> %d cells" % (plain_cells, styled_cells))
for ext in ("pdf", "png"):
    path = os.path.join(out_dir, "foot_styled." + ext)
    SaveData(path, proxy=effected.strokes, View=drawing.view)
    check(os.path.isfile(path) and os.path.getsize(path) > 1000, "SaveData wrote the %s" % ext)
# Save Data without a view (as the GUI's menu makes it): the strokes' own page.
page = os.path.join(out_dir, "foot_saved.svg")
SaveData(page, proxy=effected.strokes)
head = open(page).read(2000) if os.path.isfile(page) else ""
check('viewBox="0 0 800 600"' in head,
      "SaveData without a view draws on the strokes' 800 x 600 page")
check(open(os.path.join(out_dir, "foot_styled.pdf"), "rb").read(5) == b"%PDF-", "a PDF")

# A writer that cannot write: an error, and no file (nor a temporary one) left behind.
missing = os.path.join(out_dir, "no-such-folder", "foot.svg")
raised = None
try:
    drawing.write(missing)
except RuntimeError as e:
    raised = str(e)
check(raised is not None and "nothing was written" in raised,
      "LineDrawing.write says when nothing was written: %s" % raised)
check(not os.path.exists(os.path.dirname(missing)), "nothing is written into a missing folder")
try:
    drawing.write(os.path.join(out_dir, "foot.jpg"))
    check(False, "a .jpg drawing is refused")
except ValueError as e:
    check("a drawing is .svg" in str(e), "a .jpg drawing is refused: %s" % e)

# A failing effect stage passes nothing on: no lines drawn without their effect.
bad = illustration.Effect("SphereEffect", Center=center, Radius=-1.0)
failing = illustration.LineDrawing(scene, effect=bad, attribute_ranges={"Width": (0.5, 4)},
                                   view=drawing.view)
failed_svg = os.path.join(out_dir, "foot_bad_effect.svg")
raised = None
try:
    failing.write(failed_svg)
except RuntimeError as e:
    raised = str(e)
# (ParaView runs the stages after a failed one, which write an empty page: write removes
# it and raises with the failed stage's error.)
check(raised is not None and "a stage failed" in raised and "radius" in raised,
      "a drawing whose effect cannot be evaluated raises with its error: %s" % raised)
check(not os.path.exists(failed_svg), "and leaves no (empty) drawing behind")
leftovers = [f for f in os.listdir(out_dir) if ".tmp" in f or f.startswith(".")]
check(not leftovers, "no temporary files left: %s" % leftovers)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("TestParaViewPlugin: all checks passed")
