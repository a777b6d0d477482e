"""What each MPI rank holds and sends in a distributed drawing (not a test; pvbatch):

    mpiexec -np N pvbatch bench_distributed.py PLUGIN.so MESH [OUT_DIR]

Draws MESH as Examples/ParaView/pvbatch_drawing.py does (RedistributeDataSet splits it
over the ranks) and prints, per rank: its triangles, its open edges (edges with one face
in its piece: the seams it sends to rank 0 besides its feature edges) and its peak
resident memory (VmHWM); for rank 0: the feature edges, the path points and the pieces'
points after visibility, the wall seconds of the drawing, and the bytes each message
carries, from those counts and the sizes of what is sent (see Docs/UserGuide.md, "In
ParaView"). Run it at 1 and 2 ranks (Testing/Benchmarks/bench_distributed.sh).
"""
import os
import sys
import time

from paraview import servermanager
from paraview.simple import (ExtractSurface, GroupDatasets, LoadPlugin, OpenDataFile,
                             ProgrammableFilter, RedistributeDataSet)

plugin, mesh = sys.argv[1:3]
out_dir = sys.argv[3] if len(sys.argv) > 3 else "/tmp"
LoadPlugin(plugin, remote=False, ns=globals())
import illustration  # noqa: E402

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
scene = GroupDatasets(Input=[OpenDataFile(mesh, registrationName="mesh")])
if ranks > 1:
    scene = ExtractSurface(Input=RedistributeDataSet(Input=scene))
scene.UpdatePipeline()
start = time.perf_counter()
drawing = illustration.LineDrawing(scene)
illustration.FrameView(drawing.view, scene.GetDataInformation().GetBounds(),
                       towards_eye=(0, 0, 1), up=(0, 1, 0), size=(1024, 1024))
drawing.write(os.path.join(out_dir, "bench_distributed_%d.svg" % ranks))
seconds = time.perf_counter() - start

# On every rank: its piece of the scene surface, its open edges, its peak memory.
probe = ProgrammableFilter(Input=drawing.surface)
probe.OutputDataSetType = "vtkPolyData"
probe.Script = """
import numpy
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, vtkDoubleArray
from vtkmodules.util.numpy_support import vtk_to_numpy
surface = self.GetPolyDataInput()
nb = surface.GetCellData().GetArray("EdgeNeighbors")
open_edges = int((vtk_to_numpy(nb) < 0).sum()) if nb is not None else 0
hwm = 0
for line in open("/proc/self/status"):
    if line.startswith("VmHWM:"):
        hwm = int(line.split()[1])
out = self.GetPolyDataOutput()
pts = vtkPoints()
pts.InsertNextPoint(0, 0, 0)
out.SetPoints(pts)
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
for name, value in (("rank", rank), ("triangles", surface.GetNumberOfPolys()),
                    ("open_edges", open_edges), ("hwm_kib", hwm)):
    a = vtkDoubleArray()
    a.SetName(name)
    a.InsertNextValue(value)
    out.GetPointData().AddArray(a)
"""
probed = servermanager.Fetch(probe)
pd = probed.GetPointData()
rows = sorted((int(pd.GetArray("rank").GetValue(i)), int(pd.GetArray("triangles").GetValue(i)),
               int(pd.GetArray("open_edges").GetValue(i)), int(pd.GetArray("hwm_kib").GetValue(i)))
              for i in range(probed.GetNumberOfPoints()))
edges = servermanager.Fetch(drawing.lines).GetNumberOfCells()
paths = servermanager.Fetch(drawing.paths).GetNumberOfPoints()
pieces = servermanager.Fetch(drawing.visibility).GetNumberOfPoints()
print("ranks %d, drawing %.2f s; rank 0: %d feature edges, %d path points, %d piece points"
      % (ranks, seconds, edges, paths, pieces))
for rank, tris, open_edges, hwm in rows:
    print("  rank %d: %d triangles, %d open edges, peak %.0f MiB" % (rank, tris, open_edges,
                                                                      hwm / 1024))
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
print("  messages: every rank's feature edges to rank 0, %.1f kB in all, and its open edges "
      "(%.1f kB in all); the paths from rank 0 to each other rank, %.1f kB; each rank's traces "
      "to rank 0, about %.1f kB" % (lines_bytes / 1e3, sum(r[2] for r in rows) * open_bytes / 1e3,
                                    paths_bytes / 1e3, 32 * pieces / 1e3))
