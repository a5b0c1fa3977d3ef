# pvbatch check: ParaView opens a .pvd written by mpsSolver with its default
# settings, sees every frame and array, and draws one vertex cell per particle.
#   pvbatch ParaViewOpens.py CASE.pvd
import sys
from paraview.simple import OpenDataFile, Show, GetActiveViewOrCreate, Render

reader = OpenDataFile(sys.argv[1])
reader.UpdatePipeline()
arrays = set(reader.PointData.keys())
missing = {"p", "U", "type", "n", "surface", "id"} - arrays
info = reader.GetDataInformation()
points, cells = info.GetNumberOfPoints(), info.GetNumberOfCells()
display = Show(reader, GetActiveViewOrCreate("RenderView"))
Render()
print("frames", len(reader.TimestepValues), "points", points, "cells", cells, "arrays", sorted(arrays))
if missing or points == 0 or cells != points or display.Representation != "Surface":
    sys.exit("ParaView check failed: missing %s, %d points, %d cells" % (sorted(missing), points, cells))
