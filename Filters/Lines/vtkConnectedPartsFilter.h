// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkConnectedPartsFilter
 * @brief   one object per connected part: split each object of a scene into its parts
 *
 * Input: a vtkPolyData or a composite data set whose vtkPolyData leaves are the objects
 * of a scene, named by their block names (vtkIllustrationMeshReader's output). Output: a
 * vtkMultiBlockDataSet with one block per connected part of every object (faces that
 * share a point, or a point position, are connected), named "NAME/part N" in the order
 * of each part's first polygon (polygons first, then strips); an object of one part keeps
 * its block and name. Point data, cell data (a Label array, say) and field data go with
 * the parts; vertices and lines go with the part of their first point. A cell that
 * refers to a point that does not exist, or an array shorter than its data, is an error.
 * Use it to draw, style or scope the bones of a skeleton stored as one mesh separately.
 * A scene of more than MaximumNumberOfParts parts is an error (each part is an object,
 * with its own data set and BVH: a million specks of scanner noise would exhaust memory).
 */
#ifndef vtkConnectedPartsFilter_h
#define vtkConnectedPartsFilter_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

class VTKILLUSTRATIONLINES_EXPORT vtkConnectedPartsFilter : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkConnectedPartsFilter* New();
  vtkTypeMacro(vtkConnectedPartsFilter, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The most parts the output may have, over all objects. Default: 100000.
  /// Range: [1, 10000000].
  vtkSetClampMacro(MaximumNumberOfParts, int, 1, 10000000);
  vtkGetMacro(MaximumNumberOfParts, int);
  ///@}

  ///@{
  /// Parts of fewer triangles than this are left out (scanner specks, a headrest's
  /// fragments); the others keep their numbers ("NAME/part N" as without the minimum).
  /// Default: 0 (every part). GetNumberOfDroppedParts: how many the last execution left out.
  vtkSetClampMacro(MinimumPartTriangles, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MinimumPartTriangles, vtkIdType);
  vtkGetMacro(NumberOfDroppedParts, vtkIdType);
  ///@}

protected:
  vtkConnectedPartsFilter() = default;
  ~vtkConnectedPartsFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType MinimumPartTriangles = 0;
  vtkIdType NumberOfDroppedParts = 0;
  int MaximumNumberOfParts = 100000;

private:
  vtkConnectedPartsFilter(const vtkConnectedPartsFilter&) = delete;
  void operator=(const vtkConnectedPartsFilter&) = delete;
};

#endif
