#!/usr/bin/env python3
"""A mesh's line drawing in a VTK render window: the shaded model on the left, its live
line drawing on the right (vtkLineDrawingMapper), one camera for both. Turn the model
with the mouse and the drawing is made again for the new view; press e to export the
drawing as it is shown (SVG, beside the mesh's name), q to quit.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/show_drawing.py \\
        Examples/Data/foot_bones_26.ply [--screenshot shot.png]

With --screenshot the window is drawn once, off screen, into the PNG (under Xvfb too).
"""
import argparse
import os

import vtk
from vtkillustration import (vtkIllustrationMeshReader, vtkIllustrationView, vtkLineDrawingMapper,
                             vtkLineDrawingWriter, vtkLineStyleFilter)
from vtkillustration.pipeline import DrawingPipeline, TwoViews

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("mesh")
parser.add_argument("--screenshot", help="draw once, off screen, into this PNG")
args = parser.parse_args()

meshes = vtkIllustrationMeshReader()
meshes.SetFileName(args.mesh)
meshes.Update()
if meshes.GetLastError():
    raise SystemExit("%s: %s" % (args.mesh, meshes.GetLastError()))

# The drawing's pipeline, for a view the mapper keeps equal to the right renderer's.
view = vtkIllustrationView()
pipeline = DrawingPipeline(meshes.GetOutputPort(), view, hidden=vtkLineStyleFilter.HIDDEN_DASHED_FAINT)
strokes = pipeline.strokes
mapper = vtkLineDrawingMapper()
mapper.SetInputConnection(strokes.GetOutputPort())
mapper.SetView(view)
views = TwoViews(meshes.GetOutputPort(), mapper, (1200, 600),
                 "line drawing: " + os.path.basename(args.mesh))
window = views.window

if args.screenshot:
    window.SetOffScreenRendering(1)
    window.Render()
    views.screenshot(args.screenshot)
    print(args.screenshot)
    raise SystemExit(0)

interactor = vtk.vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())


def key(obj, _):
    if obj.GetKeySym() == "e":
        writer = vtkLineDrawingWriter()
        writer.SetInputConnection(strokes.GetOutputPort())
        writer.SetView(view)
        name = os.path.splitext(os.path.basename(args.mesh))[0] + "_drawing.svg"
        writer.SetFileName(name)
        writer.Write()
        print(writer.GetLastError() or name)


interactor.AddObserver("KeyPressEvent", key)
window.Render()
interactor.Start()
