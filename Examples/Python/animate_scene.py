#!/usr/bin/env python3
"""A mesh and a scene document with an "animation" section in, one SVG per frame out:
the animation engine (vtkIllustrationAnimation) driving the pipeline of draw_scene.py,
which re-executes each frame only what the frame changed. The same frames as
`illustrate animate MESH SCENE.json -o OUT_%03d.svg`.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/animate_scene.py \\
        MESH.ply SCENE.json OUT_%03d.svg
"""
import sys

from vtkillustration import (vtkFeatureLineChainer, vtkFeatureLineExtractor,
                             vtkIllustrationAnimation, vtkIllustrationMeshReader,
                             vtkIllustrationObjectHierarchy, vtkIllustrationSceneReader,
                             vtkIllustrationView, vtkIllustrativeEffectFilter,
                             vtkLineDrawingWriter, vtkLineStyleFilter, vtkLineVisibilityFilter,
                             vtkSceneSurfaceFilter)

if len(sys.argv) != 4:
    sys.exit("usage: animate_scene.py MESH SCENE.json OUT_%03d.svg")
mesh, scene, pattern = sys.argv[1:]

meshes = vtkIllustrationMeshReader()
meshes.SetFileName(mesh)
meshes.Update()
if meshes.GetLastError():
    sys.exit("%s: %s" % (mesh, meshes.GetLastError()))

view = vtkIllustrationView()
hierarchy = vtkIllustrationObjectHierarchy()
effects = vtkIllustrativeEffectFilter()
strokes = vtkLineStyleFilter()
animation = vtkIllustrationAnimation()
writer = vtkLineDrawingWriter()
reader = vtkIllustrationSceneReader()
reader.SetFileName(scene)
reader.SetEffectFilter(effects)
reader.SetStyleFilter(strokes)
reader.SetObjectHierarchy(hierarchy)
reader.SetView(view)
reader.SetAnimation(animation)
reader.SetDrawingWriter(writer)  # labels
if not reader.Read():
    sys.exit("%s: %s" % (scene, reader.GetLastError()))
if not reader.GetHasCamera():
    view.SetNamedView("iso", meshes.GetOutputDataObject(0), False)

surface = vtkSceneSurfaceFilter()
surface.SetInputConnection(meshes.GetOutputPort())
lines = vtkFeatureLineExtractor()
lines.SetInputConnection(surface.GetOutputPort())
lines.SetView(view)
lines.SetObjectHierarchy(hierarchy)
paths = vtkFeatureLineChainer()
paths.SetInputConnection(lines.GetOutputPort())
paths.FollowPreviousContoursOn()  # contours keep their parameterisation from frame to frame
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

# The animation engine sets the stages to each frame's time.
animation.SetEffectFilter(effects)
animation.SetStyleFilter(strokes)
animation.SetObjectHierarchy(hierarchy)
animation.SetView(view)
for frame in range(animation.GetNumberOfFrames()):
    if not animation.SetFrame(frame):
        sys.exit("%s: %s" % (scene, animation.GetLastError()))
    writer.SetFileName(pattern % frame)
    writer.Write()
    if writer.GetErrorCode():
        sys.exit(writer.GetLastError())
print("%d frames: %s" % (animation.GetNumberOfFrames(), pattern))
