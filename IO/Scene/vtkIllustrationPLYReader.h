// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationPLYReader
 * @brief   read a PLY file (ASCII, binary little or big endian) into a vtkPolyData, checked
 *
 * vtkIllustrationPLYReader reads the "vertex" element's x, y and z (float points, double
 * ones when any coordinate is stored as double or as a 32-bit integer) and the "face"
 * element's list vertex_indices (or vertex_index) as polygons, in file order, each face as
 * it is (an n-gon stays one cell). Point data, when the vertices have them: Normals (nx,
 * ny, nz; float), RGB or RGBA (red, green, blue and alpha; unsigned char, float colours
 * scaled from [0, 1]), TCoords (u and v, s and t, or texture_u and texture_v; float). Cell
 * data: RGB or RGBA of the faces. Other elements and properties are read past. The
 * names are those of VTK's vtkPLYReader, which this reader replaces where speed or a
 * malformed file matters: it maps the file and converts the vertices in parallel, and it
 * checks everything before it trusts it. A header that does not parse, a body shorter than
 * the elements the header announces, a list length that is negative or over a million, a
 * face that names a vertex that does not exist, an ASCII value that is not a number: the
 * read fails with GetLastError() (one line, without the file name), an error event, and an
 * empty output, never a crash or a read past the file. A UTF-8 byte-order mark and CR or
 * CRLF line ends in the header (and an ASCII body) are read as a text editor writes them.
 *
 * @sa vtkIllustrationMeshReader vtkPLYReader
 */
#ifndef vtkIllustrationPLYReader_h
#define vtkIllustrationPLYReader_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationPLYReader : public vtkPolyDataAlgorithm
{
public:
  static vtkIllustrationPLYReader* New();
  vtkTypeMacro(vtkIllustrationPLYReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Whether the file starts as a PLY file does (its first line is "ply").
  static bool CanReadFile(const char* name);

  /// Why the last read failed; empty after a success.
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkIllustrationPLYReader();
  ~vtkIllustrationPLYReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string LastError;

private:
  vtkIllustrationPLYReader(const vtkIllustrationPLYReader&) = delete;
  void operator=(const vtkIllustrationPLYReader&) = delete;
};

#endif
