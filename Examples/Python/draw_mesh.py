#!/usr/bin/env python3
"""The same pipeline as Examples/Cxx/DrawMesh.cxx, from Python.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/draw_mesh.py \
        Examples/Data/foot_bones_26.ply foot.svg
"""
import math
import sys

from vtkmodules.vtkIOPLY import vtkPLYReader

from vtkillustration import (vtkFeatureLineChainer, vtkFeatureLineExtractor, vtkIllustrationView,
                             vtkLineDrawingWriter, vtkLineStyleFilter, vtkLineVisibilityFilter,
                             vtkSceneSurfaceFilter)

mesh, output = sys.argv[1], sys.argv[2]
reader = vtkPLYReader()
reader.SetFileName(mesh)
reader.Update()
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2

view = vtkIllustrationView()
view.SetImageSize(1024, 768)
camera = view.GetCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 1.5 * r, c[1] + 1.5 * r, c[2] + 3.0 * r)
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
visibility.CullOccludersOn()  # one drawing: BVHs of only the faces that can hide a line
strokes = vtkLineStyleFilter()
strokes.SetInputConnection(visibility.GetOutputPort())
strokes.SetView(view)
strokes.SetHiddenLineMode(vtkLineStyleFilter.HIDDEN_DASHED)
writer = vtkLineDrawingWriter()
writer.SetInputConnection(strokes.GetOutputPort())
writer.SetView(view)
writer.SetFileName(output)
writer.Write()
if writer.GetErrorCode():
    sys.exit(writer.GetLastError())
print(output)
