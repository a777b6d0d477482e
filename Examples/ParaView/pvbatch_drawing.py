"""A line drawing with pvbatch, in one process or distributed over MPI ranks:

    pvbatch pvbatch_drawing.py PLUGIN.so MESH [MESH ...] -o OUT.svg [--size WxH]
            [--hidden omit|dashed|faint] [--from X,Y,Z] [--up X,Y,Z] [--sweep X,Y,Z]
            [--stats OUT.json] [--no-global-ids]
    mpiexec -np 4 pvbatch pvbatch_drawing.py PLUGIN.so MESH ... -o OUT.svg

Each mesh (any format ParaView opens) is an object named after its file. With more than
one process, RedistributeDataSet splits each object over the ranks: each holds its piece
of the triangles; the plug-in's stages join the feature lines along the seams between the
pieces, trace visibility against every rank's piece, and rank 0 writes the drawing (see
Docs/UserGuide.md, "In ParaView"). The view frames the whole scene from --from (default
1,1,1) with --up (default 0,0,1); OUT may be .svg, .pdf, .eps, .png or .tif. With
--sweep, a plane sweep effect (paper 000, figure 2) widens the lines along that direction
over the scene's extent, which every rank's piece contributes to. Before the split each
object gets ParaView's GenerateGlobalIds (numbered in the file's order, on rank 0, which
reads the file), so that the distributed drawing is the one-process drawing byte for byte;
--no-global-ids leaves them out (paths may then run the other way).
"""
import argparse
import os

from paraview import servermanager
from paraview.simple import (ExtractSurface, GenerateGlobalIds, GroupDatasets, LoadPlugin,
                             OpenDataFile, RedistributeDataSet)

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("plugin")
parser.add_argument("meshes", nargs="+")
parser.add_argument("-o", "--output", required=True)
parser.add_argument("--size", default="1024x768")
parser.add_argument("--hidden", default="omit", choices=["omit", "dashed", "faint"])
parser.add_argument("--from", dest="towards", default="1,1,1")
parser.add_argument("--up", default="0,0,1")
parser.add_argument("--sweep", metavar="X,Y,Z",
                    help="a plane sweeping along this direction over the scene drives Width")
parser.add_argument("--stats", help="write the feature edges' count by type to this JSON file")
parser.add_argument("--no-global-ids", action="store_true",
                    help="split the objects without numbering their points and cells first")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
import illustration  # noqa: E402 (importable once the plug-in is loaded)

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
objects = []
for mesh in args.meshes:
    if not os.path.isfile(mesh):
        raise SystemExit("pvbatch_drawing: no file %s" % mesh)
    stem = os.path.splitext(os.path.basename(mesh))[0]
    reader = OpenDataFile(mesh, registrationName=stem if ranks == 1 else stem + " (file)")
    if reader is None:
        raise SystemExit("pvbatch_drawing: ParaView cannot open %s" % mesh)
    if ranks > 1:
        # Each rank gets a piece of the object, a polygonal surface again (redistributed
        # one object at a time: RedistributeDataSet on a multiblock can give a rank two
        # partitions of a block, of which ExtractSurface keeps the first only). Global
        # ids numbered before the split (the reader gives rank 0 the whole file) let
        # rank 0 order the lines as one process does, so that the drawing is the same.
        if not args.no_global_ids:
            reader = GenerateGlobalIds(Input=reader)
        reader = ExtractSurface(Input=RedistributeDataSet(Input=reader), registrationName=stem)
    objects.append(reader)
scene = GroupDatasets(Input=objects)
scene.UpdatePipeline()
effect = None
if args.sweep:
    effect = illustration.Effect("PlaneSweepEffect", Origin=[0, 0, 0],
                                 Direction=[float(v) for v in args.sweep.split(",")])
drawing = illustration.LineDrawing(scene, hidden=args.hidden.capitalize(), effect=effect,
                                   attribute_ranges={"Width": (0.3, 3.0)} if effect else None)
width, height = (int(v) for v in args.size.lower().split("x"))
illustration.FrameView(drawing.view, scene.GetDataInformation().GetBounds(),
                       towards_eye=[float(v) for v in args.towards.split(",")],
                       up=[float(v) for v in args.up.split(",")], size=(width, height))
drawing.write(args.output)
if args.stats:
    import json
    edges = servermanager.Fetch(drawing.lines)  # every rank's lines (rank 0 holds them)
    types = edges.GetCellData().GetArray("EdgeType")
    counts = {}
    for i in range(types.GetNumberOfTuples() if types else 0):
        counts[str(int(types.GetValue(i)))] = counts.get(str(int(types.GetValue(i))), 0) + 1
    result = {"ranks": ranks, "edges_by_type": counts}
    if drawing.effects is not None:
        lines = servermanager.Fetch(drawing.effects)
        widths = lines.GetPointData().GetArray("Width")
        values = [widths.GetValue(i) for i in range(widths.GetNumberOfTuples())]
        result["width"] = [min(values), max(values), sum(values) / len(values)]
    with open(args.stats, "w") as f:
        json.dump(result, f, indent=1)
print("pvbatch_drawing: %d rank(s), %d triangles, wrote %s"
      % (ranks, drawing.surface.GetDataInformation().GetNumberOfCells(), args.output))
