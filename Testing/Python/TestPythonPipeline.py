"""The module from Python: build the pipeline, check counts and arrays, write a drawing."""
import os
import sys
import tempfile

from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource

import vtkillustration
from vtkillustration import (vtkFeatureLineChainer, vtkFeatureLineExtractor, vtkIllustrationView,
                             vtkLineDrawingWriter, vtkLineStyleFilter, vtkLineVisibilityFilter,
                             vtkSceneSurfaceFilter)

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("CHECK failed:", what, file=sys.stderr)


cube = vtkCubeSource()
cube.Update()
view = vtkIllustrationView()
camera = view.GetCamera()
camera.SetPosition(3.0, 2.5, 2.0)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 1, 0)

surface = vtkSceneSurfaceFilter()
surface.SetInputConnection(cube.GetOutputPort())
extractor = vtkFeatureLineExtractor()
extractor.SetInputConnection(surface.GetOutputPort())
extractor.SetView(view)
chainer = vtkFeatureLineChainer()
chainer.SetInputConnection(extractor.GetOutputPort())
visibility = vtkLineVisibilityFilter()
visibility.SetInputConnection(chainer.GetOutputPort())
visibility.SetOccluderConnection(surface.GetOutputPort())
visibility.SetView(view)
visibility.Update()

edges = extractor.GetOutput()
check(edges.GetNumberOfLines() == 12, "12 cube edges")
types = edges.GetCellData().GetArray("EdgeType")
flags = edges.GetCellData().GetArray("EdgeFlags")
contours = sum(1 for i in range(flags.GetNumberOfTuples())
               if flags.GetValue(i) & (1 << vtkFeatureLineExtractor.CONTOUR))
creases = sum(1 for i in range(types.GetNumberOfTuples())
              if types.GetValue(i) == vtkFeatureLineExtractor.CREASE)
# Every edge is a crease (anchored on the model), six of them on the silhouette.
check(contours == 6 and creases == 12, "12 creases, 6 of them contours")
check(vtkFeatureLineExtractor.GetEdgeTypeName(vtkFeatureLineExtractor.CREASE) == "crease",
      "edge type names")

out = visibility.GetOutput()
vis = out.GetCellData().GetArray("Visible")
check(vis is not None, "Visible array")
visible = [vis.GetValue(i) for i in range(vis.GetNumberOfTuples())]
# Six silhouette creases and three at the near corner visible, three creases hidden.
check(visible.count(1) == 9 and visible.count(0) == 3, "9 visible, 3 hidden pieces: %s" % visible)
for name in ("PathId", "PathParameter", "EdgeType", "ObjectId", "Visible"):
    check(out.GetPointData().GetArray(name) is not None, "point array " + name)

# A camera move re-executes extraction and visibility, not the source or the scene stage,
# and builds no BVH.
source_time = cube.GetOutput().GetMTime()
surface_time = surface.GetOutput().GetMTime()
builds = visibility.GetLocator().GetNumberOfObjectBuilds()
camera.SetPosition(-3.0, 2.5, 2.0)
visibility.Update()
check(cube.GetOutput().GetMTime() == source_time, "the source is not re-executed")
check(surface.GetOutput().GetMTime() == surface_time, "the scene stage is not re-executed")
check(extractor.GetOutput().GetMTime() > surface_time, "extraction re-executed")
check(visibility.GetLocator().GetNumberOfObjectBuilds() == builds, "no BVH build for a camera move")

# Occluders culled to the lines' rays (one drawing): the same pieces, from fewer triangles.
ball = vtkSphereSource()
ball.SetCenter(0.4, 0.2, -1.2)
ball.SetThetaResolution(300)
ball.SetPhiResolution(150)  # (culled from 65,536 faces)
pair = vtkMultiBlockDataSet()
pair.SetBlock(0, cube.GetOutput())
ball.Update()
pair.SetBlock(1, ball.GetOutput())
scene = vtkSceneSurfaceFilter()
scene.SetInputData(pair)
scene_lines = vtkFeatureLineExtractor()
scene_lines.SetInputConnection(scene.GetOutputPort())
scene_lines.SetView(view)
scene_paths = vtkFeatureLineChainer()
scene_paths.SetInputConnection(scene_lines.GetOutputPort())
drawn = {}
for cull in (False, True):
    v = vtkLineVisibilityFilter()
    v.SetInputConnection(scene_paths.GetOutputPort())
    v.SetOccluderConnection(scene.GetOutputPort())
    v.SetView(view)
    v.SetCullOccluders(cull)
    v.Update()
    o = v.GetOutput()
    drawn[cull] = (o.GetNumberOfPoints(), o.GetNumberOfLines(),
                   [o.GetCellData().GetArray("Visible").GetValue(i) for i in range(o.GetNumberOfCells())],
                   [o.GetPoint(i) for i in range(o.GetNumberOfPoints())],
                   v.GetLocator().GetNumberOfTracedTriangles(), v.GetLocator().GetNumberOfTriangles())
check(drawn[True][:4] == drawn[False][:4], "culled occluders: the same pieces")
check(drawn[False][2].count(0) > 0, "culled occluders: some pieces hidden")
check(drawn[False][4] == drawn[False][5], "every triangle traced without culling")
check(0 < drawn[True][4] < drawn[True][5] // 2,
      "culled occluders: fewer triangles traced (%d of %d)" % drawn[True][4:])

# Effects from Python: a sphere on Width, re-evaluated alone when it changes.
from vtkillustration import vtkIllustrativeEffectFilter, vtkSphereEffect
sphere = vtkSphereEffect()
sphere.SetCenter(0.5, 0.5, 0.5)
sphere.SetRadius(1.0)
effects = vtkIllustrativeEffectFilter()
effects.SetInputConnection(visibility.GetOutputPort())
effects.SetEffect(sphere)
effects.Update()
width = effects.GetOutput().GetPointData().GetArray("Width")
check(width is not None and abs(width.GetRange()[1] - 3.0) < 1e-6, "Width from a sphere effect")
before = visibility.GetOutput().GetMTime()
sphere.SetRadius(2.0)
effects.Update()
check(visibility.GetOutput().GetMTime() == before, "visibility not re-executed for an effect change")

with tempfile.TemporaryDirectory() as tmp:
    view.SetImageSize(400, 300)
    strokes = vtkLineStyleFilter()
    strokes.SetInputConnection(visibility.GetOutputPort())
    strokes.SetView(view)
    writer = vtkLineDrawingWriter()
    writer.SetInputConnection(strokes.GetOutputPort())
    writer.SetView(view)
    path = os.path.join(tmp, "cube.svg")
    writer.SetFileName(path)
    writer.Write()
    check(writer.GetErrorCode() == 0, "write succeeded")
    text = open(path).read()
    check(text.count("<path") == 9, "9 paths in the SVG")

# A torus from vtkParametricFunctionSource: its wrap-around faces are wound against the
# rest in a way no orientation fixes (the flood meets itself with the other sign), so
# those parts keep their faces' own winding: every vertex normal points out of the tube
# (half of them pointed in when the flood's signs were used).
import math
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
torus = vtkParametricTorus()
torus.SetRingRadius(1)
torus.SetCrossSectionRadius(0.3)
source = vtkParametricFunctionSource()
source.SetParametricFunction(torus)
source.SetUResolution(60)
source.SetVResolution(60)
ring = vtkSceneSurfaceFilter()
ring.SetInputConnection(source.GetOutputPort())
ring.Update()
out = ring.GetOutput()
normals = out.GetPointData().GetNormals()
inward = 0
for i in range(out.GetNumberOfPoints()):
    x, y, z = out.GetPoint(i)
    r = math.hypot(x, y)
    radial = (x - x / r, y - y / r, z)
    inward += sum(a * b for a, b in zip(radial, normals.GetTuple3(i))) <= 0
check(out.GetNumberOfPoints() > 3000 and inward == 0,
      "a parametric torus's vertex normals all point out (%d of %d in)" % (inward, out.GetNumberOfPoints()))

print("TestPythonPipeline: module %s, %d failure(s)" % (vtkillustration.__name__, len(failures)))
sys.exit(1 if failures else 0)
