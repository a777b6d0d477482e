"""vtkLineDrawingMapper in a VTK render window (run under Xvfb): the window shows what the
writer exports for the same view (ink pixels compared within a pixel, both ways); the
view follows the renderer's camera and size; a render that changes nothing rebuilds
nothing, a camera move re-executes the view's stages and rebuilds the triangles once,
a resize draws within the new size; no input or an empty drawing renders without error.
    TestLineDrawingMapper.py FOOT_BONES.ply OUT_DIR
"""
import math
import os
import sys

import vtk
from vtkillustration import (vtkIllustrationView, vtkLineDrawingExporter, vtkLineDrawingMapper,
                             vtkLineDrawingWriter)
from vtkillustration.pipeline import DrawingPipeline

from drawing_window import show

mesh, out_dir = sys.argv[1], sys.argv[2]
os.makedirs(out_dir, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("CHECK failed:", what)


reader = vtk.vtkPLYReader()
reader.SetFileName(mesh)
reader.Update()
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2

view = vtkIllustrationView()
pipeline = DrawingPipeline(reader.GetOutputPort(), view)
surface, lines, strokes = pipeline.surface, pipeline.lines, pipeline.strokes
strokes.SetLineWidth(2.0)

runs = {"surface": 0, "lines": 0, "strokes": 0}
for name, f in (("surface", surface), ("lines", lines), ("strokes", strokes)):
    f.AddObserver("EndEvent", lambda *a, n=name: runs.__setitem__(n, runs[n] + 1))

mapper = vtkLineDrawingMapper()
mapper.SetInputConnection(strokes.GetOutputPort())
mapper.SetView(view)
actor, renderer, window = show(mapper, (480, 360), 8)  # anti-aliased, as the export is
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 1.5 * r, c[1] + 1.5 * r, c[2] + 3.0 * r)
camera.SetViewUp(0, 1, 0)
window.Render()

# The view follows the renderer.
check(tuple(view.GetImageSize()) == (480, 360), "the view takes the renderer's size %r" % (view.GetImageSize(),))
check(view.GetCamera().GetPosition() == camera.GetPosition(), "the view takes the renderer's camera")
check(mapper.GetNumberOfVisibleStrokes() > 100 and mapper.GetNumberOfHiddenStrokes() > 100,
      "visible and hidden strokes drawn (%d, %d)" % (mapper.GetNumberOfVisibleStrokes(),
                                                     mapper.GetNumberOfHiddenStrokes()))
tris = mapper.GetTriangles()
b = tris.GetBounds()
check(tris.GetNumberOfPolys() > 1000 and b[0] >= -5 and b[1] <= 485 and b[2] >= -5 and b[3] <= 365,
      "triangles within the window (%d, %r)" % (tris.GetNumberOfPolys(), b))


def ink(image):
    """The pixels darker than mid-grey ((x, y), y from the top) and the total darkness
    (the ink, in whole black pixels: anti-aliasing spreads it, it does not add to it)."""
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    n = scalars.GetNumberOfComponents()
    found, darkness = set(), 0.0
    for y in range(dims[1]):
        for x in range(dims[0]):
            i = y * dims[0] + x
            v = sum(scalars.GetComponent(i, k) for k in range(min(3, n))) / min(3, n)
            darkness += (255.0 - v) / 255.0
            if v < 128:
                found.add((x, dims[1] - 1 - y))  # VTK images start at the bottom row
    return found, darkness


grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
png = vtk.vtkPNGWriter()
png.SetFileName(os.path.join(out_dir, "mapper_window.png"))
png.SetInputConnection(grab.GetOutputPort())
png.Write()
shown, shown_ink = ink(grab.GetOutput())

writer = vtkLineDrawingWriter()
writer.SetInputConnection(strokes.GetOutputPort())
writer.SetView(view)
writer.SetFileName(os.path.join(out_dir, "mapper_export.png"))
writer.Write()
check(writer.GetErrorCode() == 0, "the export is written (%s)" % writer.GetLastError())
exported_reader = vtk.vtkPNGReader()
exported_reader.SetFileName(os.path.join(out_dir, "mapper_export.png"))
exported_reader.Update()
exported, exported_ink = ink(exported_reader.GetOutput())


def near(a, b):
    """The share of the pixels of `a` with a pixel of `b` within one pixel."""
    if not a:
        return 0.0
    hits = sum(1 for (x, y) in a if any((x + dx, y + dy) in b for dx in (-1, 0, 1) for dy in (-1, 0, 1)))
    return hits / len(a)


shown_near, exported_near = near(shown, exported), near(exported, shown)
ratio = shown_ink / max(1.0, exported_ink)
print("ink: window %.0f, export %.0f; dark pixels within a pixel of the other's: %.3f, %.3f" % (
    shown_ink, exported_ink, shown_near, exported_near))
check(len(exported) > 2000, "the export has ink (%d pixels)" % len(exported))
check(0.75 < ratio < 1.33, "as much ink in the window as in the export (%.2f)" % ratio)
check(shown_near > 0.95 and exported_near > 0.9,
      "the window's ink lies on the export's and the export's on the window's (%.3f, %.3f)" %
      (shown_near, exported_near))

# Labels: with a writer's label settings the window shows the labels that writer writes,
# each text's pixels where the export has them; an unset label colour follows the
# renderer's background (white on black).
writer.LabelsOn()
writer.SetLabelFontSize(16)
mapper.SetLabelSettings(writer)
window.Render()
check(mapper.GetNumberOfLabels() == 1 and mapper.GetTextQuads().GetNumberOfPolys() == 2,
      "the window shows the object's label (%d labels)" % mapper.GetNumberOfLabels())
quads = mapper.GetTextQuads()
qb = quads.GetBounds()
grab.Modified()
grab.Update()
png.SetFileName(os.path.join(out_dir, "mapper_window_labels.png"))
png.Write()
shown_l, _ = ink(grab.GetOutput())
writer.SetFileName(os.path.join(out_dir, "mapper_export_labels.png"))
writer.Write()
check(writer.GetNumberOfLabels() == 1, "the export has the label")
exported_reader.SetFileName(os.path.join(out_dir, "mapper_export_labels.png"))
exported_reader.Modified()
exported_reader.Update()
exported_l, _ = ink(exported_reader.GetOutput())
# The text's rectangle (y from the top, as ink() gives them).
in_text = lambda pts: {(x, y) for (x, y) in pts if qb[0] <= x < qb[1] and 360 - qb[3] <= y < 360 - qb[2]}
text_shown, text_exported = in_text(shown_l), in_text(exported_l)
print("label text: %d dark pixels in the window, %d in the export" % (len(text_shown), len(text_exported)))
check(len(text_exported) > 30 and near(text_shown, text_exported) > 0.95 and near(text_exported, text_shown) > 0.95,
      "the label's text is drawn where the export draws it (%d, %d pixels; %.3f, %.3f)" % (
          len(text_shown), len(text_exported), near(text_shown, text_exported), near(text_exported, text_shown)))
check(len(shown_l) > len(shown), "the label adds ink to the window")
image = mapper.GetTextImage()
alpha = image.GetPointData().GetScalars()
rgb = lambda: max(alpha.GetComponent(i, 0) for i in range(alpha.GetNumberOfTuples()) if alpha.GetComponent(i, 3) > 0)
check(rgb() == 0, "black text on a white background")
renderer.SetBackground(0, 0, 0)
window.Render()
alpha = mapper.GetTextImage().GetPointData().GetScalars()
check(min(alpha.GetComponent(i, 0) for i in range(alpha.GetNumberOfTuples()) if alpha.GetComponent(i, 3) > 0) == 255,
      "white text on a black background")
renderer.SetBackground(1, 1, 1)
mapper.SetLabelSettings(None)
window.Render()
check(mapper.GetNumberOfLabels() == 0 and mapper.GetTextQuads().GetNumberOfPolys() == 0, "no label settings: no labels")
writer.LabelsOff()

# A translucent stroke is blended once, as the writer blends it: black strokes at opacity
# 0.5 that turn sharply (their joints and ends overlap when drawn as quads and discs) give
# mid-grey wherever they cover, nowhere darker, in the window as in the export: one of
# constant width, one whose width varies from 6 to 18 pixels at each point, a straight
# one whose width swells from 10 to 30 and back, a straight one with a point in its
# middle, and a half circle sampled every 0.1 pixel.
def translucent_strokes():
    pts, polys = vtk.vtkPoints(), vtk.vtkCellArray()
    width = vtk.vtkDoubleArray()
    width.SetName("Width")
    opacity = vtk.vtkDoubleArray()
    opacity.SetName("Opacity")
    zigzag = [(20, 50), (80, 110), (140, 55), (150, 120), (100, 170), (60, 140)]
    arc = [(165 + 40 * math.cos(math.pi * k / 1250), 270 + 40 * math.sin(math.pi * k / 1250)) for k in range(1251)]
    shapes = [([(x, y) for x, y in zigzag], lambda k: 12.0),
              ([(x + 150, y) for x, y in zigzag], lambda k: 6 + 12 * k / 5),
              ([(20, 230), (85, 230), (150, 230)], lambda k: (10, 30, 10)[k]),
              ([(180, 230), (245, 230), (310, 230)], lambda k: 20.0),
              (arc, lambda k: 12.0)]
    for line, widths in shapes:
        polys.InsertNextCell(len(line))
        for k, (x, y) in enumerate(line):
            polys.InsertCellPoint(pts.InsertNextPoint(x, y, 0))
            width.InsertNextValue(widths(k))
            opacity.InsertNextValue(0.5)
    data = vtk.vtkPolyData()
    data.SetPoints(pts)
    data.SetLines(polys)
    data.GetPointData().AddArray(width)
    data.GetPointData().AddArray(opacity)
    flag = vtk.vtkIntArray()
    flag.SetName("ImageSpace")
    flag.InsertNextValue(1)
    data.GetFieldData().AddArray(flag)
    return data


def greys(image):
    """The pixels' mean of RGB, by (x, y) with y from the top."""
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    n = min(3, scalars.GetNumberOfComponents())
    return {(x, dims[1] - 1 - y): sum(scalars.GetComponent(y * dims[0] + x, k) for k in range(n)) / n
            for y in range(dims[1]) for x in range(dims[0])}


glass = translucent_strokes()
glass_mapper = vtkLineDrawingMapper()
glass_mapper.SetInputData(glass)
_, _, glass_window = show(glass_mapper, (330, 330), 0)  # whole pixels: each covered once or not
glass_window.Render()
glass_grab = vtk.vtkWindowToImageFilter()
glass_grab.SetInput(glass_window)
glass_grab.Update()
png.SetInputConnection(glass_grab.GetOutputPort())
png.SetFileName(os.path.join(out_dir, "mapper_translucent.png"))
png.Write()
png.SetInputConnection(grab.GetOutputPort())
shown_g = greys(glass_grab.GetOutput())
covered = [v for v in shown_g.values() if v < 250]
print("translucent strokes: %d pixels covered, darkest %.0f" % (len(covered), min(covered or [255])))
check(len(covered) > 12000 and min(covered) > 120 and
      sum(1 for v in covered if abs(v - 127.5) < 3) > 0.97 * len(covered),
      "translucent strokes are blended once: mid-grey where they cover, nowhere darker (%d pixels, darkest %.0f)" % (
          len(covered), min(covered or [255])))
glass_view = vtkIllustrationView()
glass_view.SetImageSize(330, 330)
glass_writer = vtkLineDrawingWriter()
glass_writer.SetInputData(glass)
glass_writer.SetView(glass_view)
glass_writer.SetFileName(os.path.join(out_dir, "mapper_translucent_export.png"))
glass_writer.Write()
exported_reader.SetFileName(os.path.join(out_dir, "mapper_translucent_export.png"))
exported_reader.Modified()
exported_reader.Update()
exported_g = greys(exported_reader.GetOutput())
inside = lambda g: {xy for xy, v in g.items() if v < 200}
grey_shown, grey_exported = inside(shown_g), inside(exported_g)
darkest_export = min(exported_g.values())
check(near(grey_shown, grey_exported) > 0.97 and near(grey_exported, grey_shown) > 0.97 and darkest_export > 120,
      "the window's grey covers what the export's does (%.3f, %.3f; the export's darkest %.0f)" % (
          near(grey_shown, grey_exported), near(grey_exported, grey_shown), darkest_export))

# A render that changes nothing rebuilds nothing and re-executes nothing.
before = dict(runs)
builds = mapper.GetNumberOfBuilds()
window.Render()
window.Render()
check(mapper.GetNumberOfBuilds() == builds and runs == before,
      "renders without a change rebuild nothing (%d -> %d builds, %r -> %r)" % (
          builds, mapper.GetNumberOfBuilds(), before, runs))
# A camera move: the view's stages run again, the scene stage does not; one rebuild.
camera.Azimuth(25)
window.Render()
check(view.GetCamera().GetPosition() == camera.GetPosition(), "the view follows a camera move")
check(mapper.GetNumberOfBuilds() == builds + 1, "one rebuild after a camera move (%d)" % (mapper.GetNumberOfBuilds() - builds))
check(runs["lines"] == before["lines"] + 1 and runs["strokes"] == before["strokes"] + 1 and
      runs["surface"] == before["surface"], "a camera move re-executes lines and strokes only (%r -> %r)" % (before, runs))
# A resize: the view takes the new size, the drawing is made again for it (centred on
# the focal point, the middle of the window).
builds = mapper.GetNumberOfBuilds()
window.SetSize(300, 500)
window.Render()
b = mapper.GetTriangles().GetBounds()
check(tuple(view.GetImageSize()) == (300, 500), "the view takes a new size (%r)" % (view.GetImageSize(),))
check(mapper.GetNumberOfBuilds() == builds + 1, "a resize rebuilds the triangles")
check(abs((b[0] + b[1]) / 2 - 150) < 45 and abs((b[2] + b[3]) / 2 - 250) < 75,
      "the drawing is centred in the new size (%r)" % (b,))
# The exporter: the window's drawing as a file, the same strokes the writer writes; with
# two viewports, both on one page of the window's size, each where it is shown.
export_svg = os.path.join(out_dir, "mapper_exported.svg")
exporter = vtkLineDrawingExporter()
exporter.SetRenderWindow(window)
exporter.SetFileName(export_svg)
exporter.Write()
check(exporter.GetLastError() == "" and exporter.GetNumberOfDrawings() == 1,
      "the exporter writes the window's drawing (%s)" % exporter.GetLastError())
svg = open(export_svg).read() if os.path.exists(export_svg) else ""
check('viewBox="0 0 300 500"' in svg, "the page is the window's size")
direct_svg = os.path.join(out_dir, "mapper_direct.svg")
writer.SetFileName(direct_svg)
writer.Write()
strip = lambda t: t[t.find("<g"):]
check(svg and strip(svg) == strip(open(direct_svg).read()),
      "one viewport: the exported strokes are the writer's, byte for byte")
# The page's background is the renderer's, as the window shows it (or, asked, the
# writer's own).
def corner_grey(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput().GetPointData().GetScalars().GetComponent(0, 0)


renderer.SetBackground(0.2, 0.2, 0.2)
window.Render()
exporter.SetFileName(os.path.join(out_dir, "mapper_exported_dark.png"))
exporter.Write()
dark = corner_grey(os.path.join(out_dir, "mapper_exported_dark.png"))
exporter.BackgroundFromRendererOff()
exporter.Write()
own = corner_grey(os.path.join(out_dir, "mapper_exported_dark.png"))
check(abs(dark - 51) <= 1 and own == 255 and exporter.GetWriter().GetBackgroundColor() == (1.0, 1.0, 1.0),
      "the exported page takes the renderer's background (%d), or the writer's (%d), which stays its own" % (dark, own))
exporter.BackgroundFromRendererOn()
exporter.SetFileName(export_svg)
renderer.SetBackground(1, 1, 1)
renderer.SetViewport(0.5, 0, 1, 1)
other = vtk.vtkRenderer()
other.SetViewport(0, 0, 0.5, 1)
window.AddRenderer(other)
other_mapper = vtkLineDrawingMapper()
other_mapper.SetInputConnection(strokes.GetOutputPort())
other_actor = vtk.vtkActor2D()
other_actor.SetMapper(other_mapper)
other.AddActor2D(other_actor)
window.SetSize(600, 300)
window.Render()
exporter.Write()
svg = open(export_svg).read()
paths = [tuple(map(float, m)) for m in __import__("re").findall(r'd="M([-0-9.]+) ([-0-9.]+)', svg)]
check(exporter.GetNumberOfDrawings() == 2 and 'inkscape:label="view 2/object 0"' in svg,
      "two viewports: two drawings, their objects named by view (%d)" % exporter.GetNumberOfDrawings())
check(any(x > 300 for x, _ in paths) and any(x < 300 for x, _ in paths),
      "the right viewport's strokes on the right half, the left's on the left")
empty_window = vtk.vtkRenderWindow()
empty_window.AddRenderer(vtk.vtkRenderer())
empty_window.SetOffScreenRendering(1)
nothing = vtkLineDrawingExporter()
nothing.SetRenderWindow(empty_window)
nothing.SetFileName(os.path.join(out_dir, "nothing.svg"))
nothing.AddObserver("ErrorEvent", lambda *a: None)
nothing.Write()
check("no line drawing" in nothing.GetLastError() and not os.path.exists(os.path.join(out_dir, "nothing.svg")),
      "a window without a drawing: an error, no file (%s)" % nothing.GetLastError())

# Without a view the strokes are drawn as they are; nothing to draw is no error.
empty = vtk.vtkPolyData()
plain = vtkLineDrawingMapper()
plain.SetInputData(empty)
actor2 = vtk.vtkActor2D()
actor2.SetMapper(plain)
renderer.AddActor2D(actor2)
window.Render()
check(plain.GetTriangles().GetNumberOfPolys() == 0, "an empty drawing renders nothing")

if failures:
    print("TestLineDrawingMapper: %d failure(s)" % len(failures))
    sys.exit(1)
print("TestLineDrawingMapper: ok")
