"""The ParaView window of Docs/images/paraview_gui.png: run by the GUI
(paraview --script=gui_pipeline.py, see screenshot_gui.sh). Loads the plug-in named by
the ILLUSTRATION_PLUGIN environment variable, opens the foot bones, builds the chain of
Illustration filters with a sphere effect on the ankle (the mesh: ILLUSTRATION_MESH, by
default Examples/Data/foot_bones_26.ply from the working folder), and shows the visibility stage's
lines, coloured by Visible, over the translucent bones."""
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate, LoadPlugin, PLYReader, Render,
                             ResetCamera, SetActiveSource, Show)

LoadPlugin(os.environ["ILLUSTRATION_PLUGIN"], remote=False, ns=globals())
import illustration  # noqa: E402

# (the GUI runs the script without __file__: the mesh from the environment, or from the
# source tree's root, where screenshot_gui.sh runs it)
mesh = os.environ.get("ILLUSTRATION_MESH", os.path.join("Examples", "Data", "foot_bones_26.ply"))
reader = PLYReader(registrationName="foot_bones_26.ply", FileNames=[os.path.abspath(mesh)])
view = GetActiveViewOrCreate("RenderView")
ankle = illustration.Effect("SphereEffect", EffectName="ankle", Center=[-2.6, 0.6, -0.6],
                            Radius=3.0)
drawing = illustration.LineDrawing(reader, hidden="Dashed", effect=ankle,
                                   attribute_ranges={"Width": (0.4, 3.5)})
view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [1, 0.6, 1], [0, 0, 0], [0, 1, 0]
bones = Show(reader, view)
bones.Opacity = 0.25
ResetCamera(view)
illustration.FollowRenderView(drawing.view, view)
lines = Show(drawing.visibility, view)
ColorBy(lines, ("POINTS", "Visible"))
lines.LineWidth = 2
lines.SetScalarBarVisibility(view, True)
Render(view)
SetActiveSource(drawing.effects)
