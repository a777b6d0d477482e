#!/usr/bin/env python3
"""A mesh and a scene document in, an SVG drawing out: the same pipeline as
Examples/Cxx/DrawScene.cxx (and `illustrate render MESH --effects SCENE`), from Python.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/draw_scene.py \\
        [--split-parts] MESH.ply SCENE.json OUT.svg
"""
import sys

from vtkillustration import (vtkConnectedPartsFilter, vtkFeatureLineChainer,
                             vtkFeatureLineExtractor, vtkIllustrationMeshReader,
                             vtkIllustrationObjectHierarchy, vtkIllustrationSceneReader,
                             vtkIllustrationView, vtkIllustrativeEffectFilter,
                             vtkLineDrawingWriter, vtkLineStyleFilter, vtkLineVisibilityFilter,
                             vtkSceneSurfaceFilter)

args = sys.argv[1:]
split = args[:1] == ["--split-parts"]
if split:
    args = args[1:]
if len(args) != 3:
    sys.exit("usage: draw_scene.py [--split-parts] MESH SCENE.json OUT.svg")
mesh, scene, output = args

meshes = vtkIllustrationMeshReader()
meshes.SetFileName(mesh)
parts = vtkConnectedPartsFilter()
parts.SetInputConnection(meshes.GetOutputPort())
objects = parts if split else meshes
objects.Update()
if meshes.GetLastError():
    sys.exit("%s: %s" % (mesh, meshes.GetLastError()))

view = vtkIllustrationView()
hierarchy = vtkIllustrationObjectHierarchy()
effects = vtkIllustrativeEffectFilter()
strokes = vtkLineStyleFilter()
writer = vtkLineDrawingWriter()
reader = vtkIllustrationSceneReader()
reader.SetFileName(scene)
reader.SetEffectFilter(effects)
reader.SetStyleFilter(strokes)
reader.SetObjectHierarchy(hierarchy)
reader.SetView(view)
reader.SetDrawingWriter(writer)  # labels
if not reader.Read():
    sys.exit("%s: %s" % (scene, reader.GetLastError()))
if not reader.GetHasCamera():
    view.SetNamedView("iso", objects.GetOutputDataObject(0), False)

surface = vtkSceneSurfaceFilter()
surface.SetInputConnection(objects.GetOutputPort())
lines = vtkFeatureLineExtractor()
lines.SetInputConnection(surface.GetOutputPort())
lines.SetView(view)
lines.SetObjectHierarchy(hierarchy)
paths = vtkFeatureLineChainer()
paths.SetInputConnection(lines.GetOutputPort())
visibility = vtkLineVisibilityFilter()
visibility.SetInputConnection(paths.GetOutputPort())
visibility.SetOccluderConnection(surface.GetOutputPort())
visibility.SetView(view)
visibility.SetObjectHierarchy(hierarchy)
effects.SetInputConnection(visibility.GetOutputPort())
effects.SetSurfaceConnection(surface.GetOutputPort())
effects.SetView(view)
effects.SetObjectHierarchy(hierarchy)
strokes.SetInputConnection(effects.GetOutputPort())
strokes.SetView(view)
strokes.SetObjectHierarchy(hierarchy)
writer.SetInputConnection(strokes.GetOutputPort())
writer.SetView(view)
writer.SetFileName(output)
writer.Write()
if writer.GetErrorCode():
    sys.exit(writer.GetLastError())
print(output)
