"""Illustrative line drawings for VTK.

Feature-line extraction, chaining and exact visibility (vtkIllustrationFilters) and
vector/raster export (vtkIllustrationRendering), wrapped from the C++ module.

    from vtkillustration import vtkFeatureLineExtractor, vtkFeatureLineChainer
    from vtkillustration import vtkLineVisibilityFilter, vtkLineDrawingWriter
"""
# The wrapped classes derive from VTK's own, which must be loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401

from .vtkIllustrationFilters import *  # noqa: F401,F403
from .vtkIllustrationRendering import *  # noqa: F401,F403

__all__ = [
    "vtkFeatureLineExtractor",
    "vtkFeatureLineChainer",
    "vtkLineVisibilityFilter",
    "vtkLineDrawingWriter",
    "vtkIllustrativeEffect",
    "vtkIllustrativeEffectGroup",
    "vtkIllustrativeEffectFilter",
    "vtkPlaneSweepEffect",
    "vtkSphereEffect",
    "vtkBoxEffect",
    "vtkImplicitFunctionEffect",
    "vtkCameraEffect",
    "vtkLitVolumeEffect",
    "vtkDepthCueEffect",
    "vtkLineStyle",
    "vtkLineStyleFilter",
]
