"""The usual line-drawing pipeline in one call, for scripts that show or draw a scene.

    from vtkillustration.pipeline import DrawingPipeline
    p = DrawingPipeline(reader.GetOutputPort(), view, effect=sphere)
    mapper.SetInputConnection(p.strokes.GetOutputPort())

The stages, each an attribute: surface (vtkSceneSurfaceFilter), lines
(vtkFeatureLineExtractor), paths (vtkFeatureLineChainer), visibility
(vtkLineVisibilityFilter), effects (vtkIllustrativeEffectFilter, only with an effect) and
strokes (vtkLineStyleFilter), all drawing for `view`. `stages` names them in order.
Examples/Python/draw_mesh.py builds the same stages one by one.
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
