#!/usr/bin/env python3
"""Style morphing (paper 001, figure 8): a CAD part drawn with a calm chordal-spline
style morphed into a sketchy one, at weights 0, 0.5 and 1.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Styles/style_morph.py \
        MESH.ply OUT_PREFIX [EXTENSION]
writes OUT_PREFIX_0.png, OUT_PREFIX_0.5.png, OUT_PREFIX_1.png (or another extension:
svg, pdf, eps, tif).
"""
import math
import sys

from vtkmodules.vtkIOPLY import vtkPLYReader

from vtkillustration import (vtkFeatureLineChainer, vtkFeatureLineExtractor, vtkIllustrationView,
                             vtkLineDrawingWriter, vtkLineStyle, vtkLineStyleFilter,
                             vtkLineVisibilityFilter, vtkSceneSurfaceFilter)

mesh, prefix = sys.argv[1], sys.argv[2]
extension = sys.argv[3] if len(sys.argv) > 3 else "png"
reader = vtkPLYReader()
reader.SetFileName(mesh)
reader.Update()
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2
view = vtkIllustrationView()
view.SetImageSize(500, 500)
camera = view.GetCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 1.6 * r, c[1] + 1.4 * r, c[2] + 2.8 * r)
camera.SetViewUp(0, 1, 0)

surface = vtkSceneSurfaceFilter()
surface.SetInputConnection(reader.GetOutputPort())
lines = vtkFeatureLineExtractor()
lines.SetInputConnection(surface.GetOutputPort())
lines.SetView(view)
paths = vtkFeatureLineChainer()
paths.SetInputConnection(lines.GetOutputPort())
visibility = vtkLineVisibilityFilter()
visibility.SetInputConnection(paths.GetOutputPort())
visibility.SetOccluderConnection(surface.GetOutputPort())
visibility.SetView(view)

# Source: one calm stroke. Target: the library's sketchy style (same interpolation).
source = vtkLineStyle()
source.SetInterpolation(vtkLineStyle.CHORDAL_SPLINE)
source.AddControlVertex(0.0, 0.0)
source.AddControlVertex(0.5, 0.0)
source.SetWidth(1.6)
target = vtkLineStyle.NewNamedStyle("sketchy")
target.SetAmplitude(2.5)

strokes = vtkLineStyleFilter()
strokes.SetInputConnection(visibility.GetOutputPort())
strokes.SetView(view)
writer = vtkLineDrawingWriter()
writer.SetInputConnection(strokes.GetOutputPort())
writer.SetView(view)
for weight in (0, 0.5, 1):
    style = vtkLineStyle.Morph(source, target, weight)
    if style is None:
        sys.exit(vtkLineStyle.GetLastMorphError())
    strokes.SetDefaultStyle(style)
    writer.SetFileName("%s_%s.%s" % (prefix, weight, extension))
    writer.Write()
    if writer.GetErrorCode():
        sys.exit(writer.GetLastError())
    print(writer.GetFileName())
