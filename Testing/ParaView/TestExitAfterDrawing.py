"""pvbatch ended by sys.exit() after a drawing exits with status 0.

    pvbatch TestExitAfterDrawing.py PLUGIN.so FOOT.ply

sys.exit() makes pvbatch exit without tearing its proxies down first: static destructors
then destroy the visibility stage, after the thread library began to shut down, and
releasing its Embree device there aborted the process (status 134). The locator now
leaves its Embree objects to the operating system when the process is exiting.
"""
import sys

from paraview.simple import GroupDatasets, LoadPlugin, PLYReader

LoadPlugin(sys.argv[1], remote=False, ns=globals())
import illustration  # noqa: E402

scene = GroupDatasets(Input=[PLYReader(FileNames=[sys.argv[2]])])
scene.UpdatePipeline()
drawing = illustration.LineDrawing(scene)
illustration.FrameView(drawing.view, scene.GetDataInformation().GetBounds())
drawing.strokes.UpdatePipeline()
strokes = drawing.strokes.GetDataInformation().GetNumberOfCells()
print("TestExitAfterDrawing: %d strokes; exiting with sys.exit(0 if strokes else 1)" % strokes)
sys.exit(0 if strokes > 100 else 1)
