"""The window the Python tests draw a vtkLineDrawingMapper in (imported by the tests that
sit beside it)."""
import vtk


def show(mapper, size, samples=None):
    """The mapper's drawing in a window of its own, off screen, on white; `samples`: the
    window's multisampling (None: VTK's default). Returns (actor, renderer, window)."""
    actor = vtk.vtkActor2D()
    actor.SetMapper(mapper)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor2D(actor)
    window = vtk.vtkRenderWindow()
    window.AddRenderer(renderer)
    window.SetSize(*size)
    if samples is not None:
        window.SetMultiSamples(samples)
    window.SetOffScreenRendering(1)
    return actor, renderer, window
