"""Paper 000's figure 3a in pvpython: a spherical volume of interest around the ankle
drives line width (Examples/Effects/foot_sphere_width.json, drawn by illustrate, is the
same figure). Run with ParaView's Python (see Docs/UserGuide.md, "In ParaView"):

    pvbatch paper_figure_sphere.py PLUGIN.so FOOT.ply OUT_DIR [--check-with ILLUSTRATE]

writes OUT_DIR/figure_3a.svg and .png, and camera.json (the view, as illustrate reads it).
With --check-with (in one process: a distributed run may run paths the other way), the
illustrate command draws the same mesh, camera and effect file and the two SVGs must be
byte-identical (exit status 1 otherwise).
"""
import json
import os
import subprocess
import sys

from paraview.simple import (CreateRenderView, Delete, GroupDatasets, LoadPlugin, PLYReader,
                             ResetCamera, Show)

args = sys.argv[1:]
check_with = None
if "--check-with" in args:
    k = args.index("--check-with")
    check_with = args[k + 1]
    del args[k:k + 2]
plugin, mesh, out_dir = args
os.makedirs(out_dir, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
import illustration  # noqa: E402 (importable once the plug-in is loaded)

stem = os.path.splitext(os.path.basename(mesh))[0]
reader = PLYReader(registrationName=stem, FileNames=[mesh])
scene = GroupDatasets(Input=[reader])

# The view: ParaView's render view frames the foot from the front-right, above.
render_view = CreateRenderView()
render_view.ViewSize = [800, 600]
Show(reader, render_view)
render_view.CameraPosition, render_view.CameraFocalPoint = [1, 0.6, 1], [0, 0, 0]
render_view.CameraViewUp = [0, 1, 0]
ResetCamera(render_view)

# The effect: the max of one sphere (a group, as effect documents have it), f_P falling
# from 1 at the centre to 0 at the radius, on Width between 0.4 and 3.5 pixels.
ankle = illustration.Effect("SphereEffect", EffectName="ankle", Center=[-2.6, 0.6, -0.6],
                            Radius=3.0, Attribute="Width")
ankle.TransferFunction.Points = [0, 1, 0.5, 0, 0.6, 0.35, 0.5, 0, 1, 0, 0.5, 0]
group = illustration.Effect("EffectGroup", BlendFunction="Max", Effects=[ankle])
drawing = illustration.LineDrawing(scene, effect=group, attribute_ranges={"Width": (0.4, 3.5)})
illustration.FollowRenderView(drawing.view, render_view)
Delete(render_view)  # only its camera was needed
del render_view
svg = os.path.join(out_dir, "figure_3a.svg")
drawing.write(svg)
drawing.write(os.path.join(out_dir, "figure_3a.png"))
camera = os.path.join(out_dir, "camera.json")
with open(camera, "w") as f:
    json.dump(illustration.CameraDocument(drawing.view), f)
print("paper_figure_sphere: wrote", svg)

if check_with:
    here = os.path.dirname(os.path.abspath(__file__))
    effects = os.path.join(here, "..", "Effects", "foot_sphere_width.json")
    reference = os.path.join(out_dir, "figure_3a_illustrate.svg")
    subprocess.run([check_with, "render", mesh, "--camera", camera, "--size", "800x600",
                    "--effects", effects, "-o", reference, "--quiet"], check=True)
    same = open(reference, "rb").read() == open(svg, "rb").read()
    print("paper_figure_sphere: the illustrate command's SVG is",
          "byte-identical" if same else "DIFFERENT")
    if not same:
        sys.exit(1)
