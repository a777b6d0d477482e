set(classes
  vtkIllustrationObjectHierarchy)

set(headers
  vtkIllustrationArrayNames.h
  vtkIllustrationFiles.h
  vtkIllustrationObjects.h
  vtkIllustrationPieces.h
  vtkIllustrationProjection.h)

vtk_module_add_module(Illustration::Core
  CLASSES ${classes}
  HEADERS ${headers})
