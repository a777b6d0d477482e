"""The usual line-drawing pipeline in one call, for scripts that show or draw a scene.

    from vtkillustration.pipeline import DrawingPipeline
    p = DrawingPipeline(reader.GetOutputPort(), view, effect=sphere)
    mapper.SetInputConnection(p.strokes.GetOutputPort())

The stages, each an attribute: surface (vtkSceneSurfaceFilter), lines
(vtkFeatureLineExtractor), paths (vtkFeatureLineChainer), visibility
(vtkLineVisibilityFilter), effects (vtkIllustrativeEffectFilter, only with an effect) and
strokes (vtkLineStyleFilter), all drawing for `view`. `stages` names them in order.
Examples/Python/draw_mesh.py builds the same stages one by one.

TwoViews is the window of the interactive examples: the shaded model on the left, its
drawing (a vtkLineDrawingMapper) on the right, one camera.
"""
from .vtkIllustrationLines import (vtkFeatureLineChainer, vtkFeatureLineExtractor,
                                   vtkLineVisibilityFilter, vtkSceneSurfaceFilter)
from .vtkIllustrationStylization import vtkIllustrativeEffectFilter, vtkLineStyleFilter


class DrawingPipeline:
    """Scene surface, feature lines, paths, visibility, effects (when given) and strokes."""

    def __init__(self, source, view, effect=None, hidden=vtkLineStyleFilter.HIDDEN_DASHED):
        self.surface = vtkSceneSurfaceFilter()
        self.surface.SetInputConnection(source)
        self.lines = vtkFeatureLineExtractor()
        self.lines.SetInputConnection(self.surface.GetOutputPort())
        self.lines.SetView(view)
        self.paths = vtkFeatureLineChainer()
        self.paths.SetInputConnection(self.lines.GetOutputPort())
        self.visibility = vtkLineVisibilityFilter()
        self.visibility.SetInputConnection(self.paths.GetOutputPort())
        self.visibility.SetOccluderConnection(self.surface.GetOutputPort())
        self.visibility.SetView(view)
        last = self.visibility
        self.effects = None
        if effect is not None:
            self.effects = vtkIllustrativeEffectFilter()
            self.effects.SetInputConnection(self.visibility.GetOutputPort())
            self.effects.SetSurfaceConnection(self.surface.GetOutputPort())
            self.effects.SetView(view)
            self.effects.SetEffect(effect)
            last = self.effects
        self.strokes = vtkLineStyleFilter()
        self.strokes.SetInputConnection(last.GetOutputPort())
        self.strokes.SetView(view)
        self.strokes.SetHiddenLineMode(hidden)

    @property
    def stages(self):
        """(name, filter) of every stage, in order."""
        names = ("surface", "lines", "paths", "visibility", "effects", "strokes")
        return [(n, getattr(self, n)) for n in names if getattr(self, n) is not None]


class TwoViews:
    """A window of two views on one camera: `source`'s shaded model (left) and the drawing
    of `mapper` (right); `left`, `right`, `window` and `drawing` (the mapper's actor)."""

    def __init__(self, source, mapper, size, title):
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the rendering back end)
        from vtkmodules.vtkFiltersGeometry import vtkCompositeDataGeometryFilter
        from vtkmodules.vtkRenderingCore import (vtkActor, vtkActor2D, vtkPolyDataMapper,
                                                 vtkRenderer, vtkRenderWindow)
        geometry = vtkCompositeDataGeometryFilter()
        geometry.SetInputConnection(source)
        shaded_mapper = vtkPolyDataMapper()
        shaded_mapper.SetInputConnection(geometry.GetOutputPort())
        shaded = vtkActor()
        shaded.SetMapper(shaded_mapper)
        self.drawing = vtkActor2D()
        self.drawing.SetMapper(mapper)
        self.left, self.right = vtkRenderer(), vtkRenderer()
        self.left.SetViewport(0, 0, 0.5, 1)
        self.right.SetViewport(0.5, 0, 1, 1)
        self.left.SetBackground(0.82, 0.84, 0.88)
        self.right.SetBackground(1, 1, 1)
        self.left.AddActor(shaded)
        self.right.AddActor2D(self.drawing)
        self.left.ResetCamera()
        self.right.SetActiveCamera(self.left.GetActiveCamera())
        self.window = vtkRenderWindow()
        self.window.SetSize(*size)
        self.window.SetWindowName(title)
        self.window.AddRenderer(self.left)
        self.window.AddRenderer(self.right)

    def screenshot(self, path):
        """The window as it is drawn now, into a PNG file."""
        from vtkmodules.vtkIOImage import vtkPNGWriter
        from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        png = vtkPNGWriter()
        png.SetFileName(path)
        png.SetInputConnection(grab.GetOutputPort())
        png.Write()
