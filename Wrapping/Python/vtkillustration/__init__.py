"""Illustrative line drawings for VTK, wrapped from the C++ modules.

- vtkIllustrationCore: vtkIllustrationView (camera, image size, DPI),
  vtkIllustrationObjectHierarchy (parents and per-object transforms)
- vtkIllustrationLines: vtkSceneSurfaceFilter, vtkFeatureLineExtractor, vtkFeatureLineChainer,
  vtkLineVisibilityFilter, vtkEmbreeOccluderLocator, vtkConnectedPartsFilter
- vtkIllustrationStylization: the effects (vtkSphereEffect, ...), vtkIllustrativeEffectGroup,
  vtkIllustrativeEffectFilter, vtkLineStyle, vtkLineStyleFilter
- vtkIllustrationSceneIO: vtkIllustrationSceneReader, vtkIllustrationSceneWriter,
  vtkIllustrationMeshReader
- vtkIllustrationDrawing: vtkLineDrawingWriter, vtkLineDrawingMapper (a render window's 2D
  mapper), vtkLineDrawingExporter (a render window's drawings to a file)
- vtkIllustrationWidgets: vtkEffectWidgetBinding (VTK's widgets placing the effects)

Every class is also importable from the package itself:

    from vtkillustration import vtkFeatureLineExtractor, vtkLineDrawingWriter
"""
# The wrapped classes derive from VTK's own, which must be loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401

from . import (vtkIllustrationCore, vtkIllustrationLines, vtkIllustrationStylization,  # noqa: F401
               vtkIllustrationSceneIO, vtkIllustrationDrawing, vtkIllustrationWidgets)
from .vtkIllustrationCore import *  # noqa: F401,F403
from .vtkIllustrationLines import *  # noqa: F401,F403
from .vtkIllustrationStylization import *  # noqa: F401,F403
from .vtkIllustrationSceneIO import *  # noqa: F401,F403
from .vtkIllustrationDrawing import *  # noqa: F401,F403
from .vtkIllustrationWidgets import *  # noqa: F401,F403

__all__ = sorted(
    name
    for module in (vtkIllustrationCore, vtkIllustrationLines, vtkIllustrationStylization,
                   vtkIllustrationSceneIO, vtkIllustrationDrawing)
    for name in dir(module)
    if name.startswith("vtk"))
