"""What each MPI rank holds and sends in a distributed drawing (not a test; pvbatch):

    mpiexec -np N pvbatch bench_distributed.py PLUGIN.so MESH [OUT_DIR]

Draws MESH as Examples/ParaView/pvbatch_drawing.py does (RedistributeDataSet splits it
over the ranks) and prints, per rank: its triangles, its open edges (edges with one face
in its piece: the seams it sends to rank 0 besides its feature edges) and its peak
resident memory (VmHWM); for rank 0: the feature edges, the path points and the pieces'
points after visibility, the wall seconds of the drawing, and the bytes each message
carries, from those counts and the sizes of what is sent (see Docs/UserGuide.md, "In
ParaView"), and the visibility trace's rays, seconds and rounds. Run it at 1 and 2 ranks (Testing/Benchmarks/bench_distributed.sh).
"""
import builtins
import os
import sys
import time

from paraview import servermanager
from paraview.simple import (ExtractSurface, GenerateGlobalIds, GroupDatasets, LoadPlugin,
                             OpenDataFile, ProgrammableFilter, RedistributeDataSet)

plugin, mesh = sys.argv[1:3]
out_dir = sys.argv[3] if len(sys.argv) > 3 else "/tmp"
LoadPlugin(plugin, remote=False, ns=globals())
import illustration  # noqa: E402

# On every rank: its piece of the scene surface, its open edges, its peak memory.
PROBE = """
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkPoints, vtkDoubleArray
surface = self.GetInputDataObject(0, 0)
if not surface.IsA("vtkPolyData"):
    surface = None  # a multiblock: the scene before the illustration stages
nb = surface.GetCellData().GetArray("EdgeNeighbors") if surface else None
open_edges = 0
if nb is not None:
    for i in range(nb.GetNumberOfValues()):
        open_edges += nb.GetValue(i) < 0
hwm = 0
for line in open("/proc/self/status"):
    if line.startswith("VmHWM:"):
        hwm = int(line.split()[1])
out = self.GetPolyDataOutput()
pts = vtkPoints()
pts.InsertNextPoint(0, 0, 0)
out.SetPoints(pts)
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
for name, value in (("rank", rank), ("triangles", surface.GetNumberOfPolys() if surface else 0),
                    ("open_edges", open_edges), ("hwm_kib", hwm)):
    a = vtkDoubleArray()
    a.SetName(name)
    a.InsertNextValue(value)
    out.GetPointData().AddArray(a)
"""


def probe(source):
    """(rank, triangles, open edges, peak KiB) of every rank, for `source`'s output there."""
    p = ProgrammableFilter(Input=source, OutputDataSetType="vtkPolyData", Script=PROBE)
    data = servermanager.Fetch(p)
    pd = data.GetPointData()
    return sorted(tuple(int(pd.GetArray(n).GetValue(i)) for n in ("rank", "triangles",
                                                                  "open_edges", "hwm_kib"))
                  for i in range(data.GetNumberOfPoints()))


ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
reader = OpenDataFile(mesh, registrationName="mesh")
if ranks > 1:  # as pvbatch_drawing.py: each object numbered, redistributed, then grouped
    reader = ExtractSurface(Input=RedistributeDataSet(Input=GenerateGlobalIds(Input=reader)))
scene = GroupDatasets(Input=[reader])
scene.UpdatePipeline()
before = probe(scene)  # read and redistributed: the peak before any illustration stage
start = time.perf_counter()
drawing = illustration.LineDrawing(scene)
illustration.FrameView(drawing.view, scene.GetDataInformation().GetBounds(),
                       towards_eye=(0, 0, 1), up=(0, 1, 0), size=(1024, 1024))
drawing.write(os.path.join(out_dir, "bench_distributed_%d.svg" % ranks))
seconds = time.perf_counter() - start
rows = probe(drawing.surface)

edges = servermanager.Fetch(drawing.lines).GetNumberOfCells()
paths = servermanager.Fetch(drawing.paths).GetNumberOfPoints()
pieces = servermanager.Fetch(drawing.visibility).GetNumberOfPoints()
print("ranks %d, drawing %.2f s; rank 0: %d feature edges, %d path points, %d piece points"
      % (ranks, seconds, edges, paths, pieces))
for (rank, tris, open_edges, hwm), first in zip(rows, before):
    print("  rank %d: %d triangles, %d open edges, peak %.0f MiB (%.0f MiB after reading and "
          "redistributing)" % (rank, tris, open_edges, hwm / 1024, first[3] / 1024))
# Bytes per message: the marshalled size of what travels (VTK's own encoding for data
# objects), and 4 doubles per trace point.
from vtkmodules.vtkCommonCore import vtkCharArray  # noqa: E402
from vtkmodules.vtkParallelCore import vtkCommunicator  # noqa: E402


def marshalled(data):
    buffer = vtkCharArray()
    vtkCommunicator.MarshalDataObject(data, buffer)
    return buffer.GetNumberOfTuples() * buffer.GetNumberOfComponents()


lines_bytes = marshalled(servermanager.Fetch(drawing.lines))
paths_bytes = marshalled(servermanager.Fetch(drawing.paths))
open_bytes = 2 * 24 + 24 + 8 + 8 + 4 + 4 + 1  # per open edge, before VTK's encoding
drawing.visibility.UpdatePropertyInformation()  # rank 0's statistics
rounds = drawing.visibility.GetProperty("NumberOfRounds").GetElement(0)
values = drawing.visibility.GetProperty("NumberOfRays").GetElement(0)
print("  visibility: %d rays on rank 0, trace %.2f s"
      % (values, drawing.visibility.GetProperty("TraceSeconds").GetElement(0)))
if ranks > 1:  # one process sends nothing
    print("  messages: every rank's feature edges to rank 0, %.1f kB in all, and its open edges "
          "(%.1f kB in all); the paths from rank 0 to each other rank, %.1f kB; the trace's "
          "values, summed over the ranks in %d rounds (all-reduce), %.1f kB from each rank"
          % (lines_bytes / 1e3, builtins.sum(r[2] for r in rows) * open_bytes / 1e3,
             paths_bytes / 1e3, rounds, 8 * values / 1e3))
