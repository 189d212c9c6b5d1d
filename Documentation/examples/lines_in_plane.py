# The lines of `pqmesh trace --line-domain conformal` drawn in the parameter plane, for
# Documentation/fields.md: each point moved to its ConformalCoordinates (u, v, 0), so that
# `pqmesh render` can show them over `pqmesh parameterize --plane`'s domain.
# Usage: python3 lines_in_plane.py LINES.vtp OUT.vtp
import sys

import vtk

reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
lines = reader.GetOutput()
uv = lines.GetPointData().GetArray("ConformalCoordinates")
if uv is None:
    sys.exit(sys.argv[1] + ": no ConformalCoordinates (trace with --line-domain conformal)")
points = vtk.vtkPoints()
points.SetDataTypeToDouble()
for i in range(lines.GetNumberOfPoints()):
    u, v = uv.GetTuple2(i)
    points.InsertNextPoint(u, v, 0)
flat = vtk.vtkPolyData()
flat.ShallowCopy(lines)
flat.SetPoints(points)
writer = vtk.vtkXMLPolyDataWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputData(flat)
writer.Write()
