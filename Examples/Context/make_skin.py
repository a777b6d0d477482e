"""An enclosing surface for a mesh: its convex hull, smoothed and pushed out a little, as
a stand-in for the skin around bones (the foot bones have none of their own).

    make_skin.py MESH.ply OUT.vtp
"""
import sys

import vtk

reader = vtk.vtkPLYReader()
reader.SetFileName(sys.argv[1])
hull = vtk.vtkDelaunay3D()
hull.SetInputConnection(reader.GetOutputPort())
surface = vtk.vtkDataSetSurfaceFilter()
surface.SetInputConnection(hull.GetOutputPort())
tris = vtk.vtkTriangleFilter()
tris.SetInputConnection(surface.GetOutputPort())
finer = vtk.vtkLinearSubdivisionFilter()
finer.SetNumberOfSubdivisions(3)
finer.SetInputConnection(tris.GetOutputPort())
smooth = vtk.vtkWindowedSincPolyDataFilter()
smooth.SetNumberOfIterations(40)
smooth.SetPassBand(0.05)
smooth.SetInputConnection(finer.GetOutputPort())
normals = vtk.vtkPolyDataNormals()
normals.SetInputConnection(smooth.GetOutputPort())
normals.ComputePointNormalsOn()
normals.SplittingOff()
normals.AutoOrientNormalsOn()
normals.Update()
bounds = normals.GetOutput().GetBounds()
push = vtk.vtkWarpVector()  # out along the normals by 3 % of the size
push.SetInputConnection(normals.GetOutputPort())
push.SetScaleFactor(0.03 * max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]))
push.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "Normals")
writer = vtk.vtkXMLPolyDataWriter()
writer.SetInputConnection(push.GetOutputPort())
writer.SetFileName(sys.argv[2])
writer.Write()
