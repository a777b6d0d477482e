set(classes
  vtkIllustrationObjectHierarchy
  vtkIllustrationView)

set(headers
  vtkIllustrationAbort.h
  vtkIllustrationArrayNames.h
  vtkIllustrationFiles.h
  vtkIllustrationObjects.h
  vtkIllustrationParameters.h
  vtkIllustrationPieces.h
  vtkIllustrationProjection.h)

vtk_module_add_module(Illustration::Core
  CLASSES ${classes}
  HEADERS ${headers})
