set(classes
  vtkIllustrationAnimation
  vtkIllustrationGLTFReader
  vtkIllustrationMeshReader
  vtkIllustrationPLYReader
  vtkIllustrationSceneReader
  vtkIllustrationSceneWriter)

# The format itself (keys, sections, tables of VTK's implicit functions), shared by the
# reader and the writer.
set(private_sources
  vtkIllustrationSceneFormat.cxx)
set(private_headers
  vtkIllustrationSceneFormat.h)

vtk_module_add_module(Illustration::SceneIO
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(Illustration::SceneIO
  PRIVATE
    nlohmann_json::nlohmann_json
    TinyGLTF::TinyGLTF)
