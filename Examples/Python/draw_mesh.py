#!/usr/bin/env python3
"""The same pipeline as Examples/Cxx/DrawMesh.cxx, from Python.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/draw_mesh.py \
        Examples/Data/foot_bones_26.ply foot.svg
"""
import math
import sys

from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import vtkCamera

from vtkillustration import (vtkFeatureLineChainer, vtkFeatureLineExtractor,
                             vtkLineDrawingWriter, vtkLineVisibilityFilter)

mesh, output = sys.argv[1], sys.argv[2]
reader = vtkPLYReader()
reader.SetFileName(mesh)
reader.Update()
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
c = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
r = math.dist((x0, y0, z0), (x1, y1, z1)) / 2

camera = vtkCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 1.5 * r, c[1] + 1.5 * r, c[2] + 3.0 * r)
camera.SetViewUp(0, 1, 0)

lines = vtkFeatureLineExtractor()
lines.SetInputConnection(reader.GetOutputPort())
lines.SetCamera(camera)
paths = vtkFeatureLineChainer()
paths.SetInputConnection(lines.GetOutputPort(0))
visibility = vtkLineVisibilityFilter()
visibility.SetInputConnection(paths.GetOutputPort())
visibility.SetOccluderConnection(lines.GetOutputPort(1))
visibility.SetCamera(camera)
visibility.SetImageSize(1024, 768)
writer = vtkLineDrawingWriter()
writer.SetInputConnection(visibility.GetOutputPort())
writer.SetCamera(camera)
writer.SetImageSize(1024, 768)
writer.SetHiddenLineMode(vtkLineDrawingWriter.HIDDEN_DASHED)
writer.SetFileName(output)
writer.Write()
if writer.GetErrorCode():
    sys.exit(writer.GetLastError())
print(output)
