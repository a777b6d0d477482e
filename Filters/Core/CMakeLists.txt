set(classes
  vtkIllustrationObjectHierarchy
  vtkIllustrationView
  vtkKeyframeTrack)

set(headers
  vtkIllustrationAbort.h
  vtkIllustrationArrayNames.h
  vtkIllustrationFiles.h
  vtkIllustrationMessages.h
  vtkIllustrationObjects.h
  vtkIllustrationOwned.h
  vtkIllustrationParallel.h
  vtkIllustrationParameters.h
  vtkIllustrationPieces.h
  vtkIllustrationProjection.h
  vtkIllustrationSetters.h)

# Helpers of the modules' own code (namespace vtkIllustration): installed for modules
# built on these, never wrapped.
vtk_module_add_module(Illustration::Core
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers})
