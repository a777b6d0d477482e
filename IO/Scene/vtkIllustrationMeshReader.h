// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationMeshReader
 * @brief   read mesh files (PLY, STL, OBJ, VTP, glTF/GLB) as the named objects of a scene
 *
 * vtkIllustrationMeshReader reads one or more mesh files into one vtkMultiBlockDataSet
 * whose blocks are the objects of the scene, each named (block metadata NAME) after its
 * file ("foot_bones_26") or, for a glTF scene, after the file and the file's own node
 * or mesh name ("brain/51_right_putamen"). glTF files are read by
 * vtkIllustrationGLTFReader at time 0 with their transforms applied (for the node tree
 * as an object hierarchy, animations, skins and morph targets use that reader
 * directly). The format follows each file's extension.
 *
 * PLY files are read by vtkIllustrationPLYReader, which checks the whole file as it reads
 * it (VTK 9.1's PLY reader crashes on a truncated one) and is several times faster; the
 * other formats are checked before VTK's reader sees them (its STL reader reads a
 * truncated file silently): a regular, non-empty file; a binary STL of exactly the size
 * its triangle count gives. Then every object must have points with finite coordinates
 * and polygons that refer to points that exist.
 *
 * A failure sets the error code, GetLastError() (one line, without the file name) and
 * GetErrorFileName(); the output is then empty. GetNumberOfTriangles() counts the
 * triangles of the polygons read (n - 2 for an n-gon).
 *
 * @sa vtkConnectedPartsFilter vtkSceneSurfaceFilter
 */
#ifndef vtkIllustrationMeshReader_h
#define vtkIllustrationMeshReader_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationMeshReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkIllustrationMeshReader* New();
  vtkTypeMacro(vtkIllustrationMeshReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The files to read, in order. SetFileName() makes `name` the only one.
  void SetFileName(const char* name);
  void AddFileName(const char* name);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const { return static_cast<int>(this->FileNames.size()); }
  const char* GetFileName(int i) const;
  ///@}

  /// The extensions read: "ply, stl, obj, vtp, gltf, glb".
  static const char* GetSupportedExtensions();

  /// Why the last read failed (empty after a success), and which file it was.
  const char* GetLastError() const { return this->LastError.c_str(); }
  const char* GetErrorFileName() const { return this->ErrorFileName.c_str(); }

  /// Triangles of the polygons read by the last execution.
  vtkGetMacro(NumberOfTriangles, vtkIdType);

protected:
  vtkIllustrationMeshReader();
  ~vtkIllustrationMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::string> FileNames;
  std::string LastError;
  std::string ErrorFileName;
  vtkIdType NumberOfTriangles = 0;

private:
  vtkIllustrationMeshReader(const vtkIllustrationMeshReader&) = delete;
  void operator=(const vtkIllustrationMeshReader&) = delete;
};

#endif
