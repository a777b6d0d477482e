// SPDX-License-Identifier: BSD-3-Clause
// clang-format off
/**
 * @file   vtkIllustrationArrayNames.h
 * @brief  Names of the data arrays that the illustration filters read and write.
 *
 * Every filter of the module refers to its arrays through these names, so that a
 * pipeline (or a user script) can rely on one spelling:
 *
 * | name              | where        | type            | meaning                                      |
 * |-------------------|--------------|-----------------|----------------------------------------------|
 * | EdgeType          | point, cell  | unsigned char   | vtkFeatureLineExtractor::EdgeTypes value     |
 * | EdgeFlags         | cell         | unsigned short  | bit (1 << type) for every type the edge has  |
 * | ObjectId          | point, cell  | int             | index of the scene object the line lies on   |
 * | FaceIds           | cell         | vtkIdType x 2   | surface triangles beside the edge (-1: none) |
 * | SegmentFaceIds    | point        | vtkIdType x 2   | FaceIds of the segment that starts here      |
 * | PathId            | point, cell  | int             | index of the chained path                    |
 * | PathParameter     | point        | double          | arc length from the path's start (world)     |
 * | PathLength        | cell         | double          | length of the whole, unbroken path (world)   |
 * | Closed            | cell         | unsigned char   | 1 for a closed loop                          |
 * | Visible           | point, cell  | unsigned char   | 1 visible, 0 hidden, 2 visible through a context object |
 * | QuantitativeInvisibility | point, cell | int      | number of surfaces in front of the point     |
 * | Normals           | point, cell  | float x 3       | surface normal beside the line               |
 * | Label             | cell         | double          | part label of a scene face (LabelArrayName)  |
 * | EdgeNeighbors     | cell         | int x 3         | face across each edge of a scene face (-1)   |
 * | EdgeClasses       | cell         | unsigned char x 3 | vtkSceneSurfaceFilter::EdgeClassBits       |
 * | ObjectNames       | field        | string          | name of each object, indexed by ObjectId     |
 * | SourcePointIds    | point        | vtkIdType       | distributed runs: smallest input GlobalIds of the points welded here (-1: none) |
 * | SourceCellIds     | cell         | vtkIdType (x 2) | distributed runs: input GlobalIds of the face's cell (lines: of FaceIds) |
 * | Width, Saturation, Opacity, Color | point | float | drawing attributes read by the exporters     |
 * | Randomness        | point        | float           | style randomness e0 (output units), by effect |
 * | StyleMorph        | point        | float           | style morph weight in [0,1], by effect       |
 * | StrokeIndex       | point, cell  | int             | stroke of a multi-stroke style               |
 * | LineEnd           | cell         | unsigned char   | vtkLineStyle::LineEnds of a stroke           |
 * | Dash              | cell         | double x 2      | dash and gap of a stroke, output units (0: solid) |
 * | ImageSpace        | field        | int             | 1: points are image coordinates (strokes)    |
 */
// clang-format on
#ifndef vtkIllustrationArrayNames_h
#define vtkIllustrationArrayNames_h

#include <cstring> // for std::strcmp

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"

#include <string>

namespace vtkIllustration
{
constexpr const char* EdgeTypeArray = "EdgeType";
constexpr const char* EdgeFlagsArray = "EdgeFlags";
constexpr const char* ObjectIdArray = "ObjectId";
constexpr const char* FaceIdsArray = "FaceIds";
constexpr const char* SegmentFaceIdsArray = "SegmentFaceIds";
constexpr const char* PathIdArray = "PathId";
constexpr const char* PathParameterArray = "PathParameter";
constexpr const char* PathLengthArray = "PathLength";
constexpr const char* ClosedArray = "Closed";
constexpr const char* VisibleArray = "Visible";
/// Values of the Visible array: lines are classified by what lies in front of them.
/// Nonzero is visible, so a reader that only asks "visible?" tests != 0.
enum VisibilityClasses
{
  HIDDEN = 0,                 // an occluding surface is in front
  VISIBLE = 1,                // nothing is in front
  VISIBLE_THROUGH_CONTEXT = 2 // only context surfaces of other objects (they hide nothing)
};
/// The class of a Visible value: 0 hidden, 2 through context, any other value visible.
inline VisibilityClasses VisibilityClassOf(double value)
{
  return value == 0.0                                       ? HIDDEN
    : value == static_cast<double>(VISIBLE_THROUGH_CONTEXT) ? VISIBLE_THROUGH_CONTEXT
                                                            : VISIBLE;
}
constexpr const char* QuantitativeInvisibilityArray = "QuantitativeInvisibility";
constexpr const char* NormalsArray = "Normals";
constexpr const char* LabelArray = "Label";
constexpr const char* EdgeNeighborsArray = "EdgeNeighbors";
constexpr const char* EdgeClassesArray = "EdgeClasses";
constexpr const char* ObjectNamesArray = "ObjectNames";
/// Distributed runs only (vtkIllustrationPieces.h): the input's global ids, per object,
/// carried so that process 0 orders the gathered lines as one process orders them.
constexpr const char* SourcePointIdsArray = "SourcePointIds";
constexpr const char* SourceCellIdsArray = "SourceCellIds";
constexpr const char* WidthArray = "Width";
constexpr const char* SaturationArray = "Saturation";
constexpr const char* OpacityArray = "Opacity";
constexpr const char* ColorArray = "Color";
constexpr const char* RandomnessArray = "Randomness";
constexpr const char* StyleMorphArray = "StyleMorph";
constexpr const char* StrokeIndexArray = "StrokeIndex";
constexpr const char* LineEndArray = "LineEnd";
constexpr const char* DashArray = "Dash";
constexpr const char* ImageSpaceArray = "ImageSpace";
// The page the strokes were made for (field arrays of vtkLineStyleFilter's output): the
// view's image size in pixels (2 values) and its resolution in dots per inch.
constexpr const char* ImageSizeArray = "ImageSize";
constexpr const char* DPIArray = "DPI";

/// Whether `name` is an array the pipeline writes for itself (an effect that drove it
/// would overwrite it): every name above but the attributes effects drive (Width,
/// Saturation, Opacity, Color, Randomness, StyleMorph).
inline bool IsReservedArrayName(const char* name)
{
  if (!name)
  {
    return false;
  }
  for (const char* reserved : { EdgeTypeArray, EdgeFlagsArray, ObjectIdArray, FaceIdsArray,
         SegmentFaceIdsArray, PathIdArray, PathParameterArray, PathLengthArray, ClosedArray,
         VisibleArray, QuantitativeInvisibilityArray, NormalsArray, LabelArray, EdgeNeighborsArray,
         EdgeClassesArray, ObjectNamesArray, SourcePointIdsArray, SourceCellIdsArray,
         StrokeIndexArray, LineEndArray, DashArray, ImageSpaceArray, ImageSizeArray, DPIArray })
  {
    if (std::strcmp(name, reserved) == 0)
    {
      return true;
    }
  }
  return false;
}

/// The Color array of `data` when it has one of at least three components, else
/// nullptr; `scale` maps its values to [0, 1] (1/255 for unsigned char arrays).
inline vtkDataArray* GetColorArray(vtkFieldData* data, double& scale)
{
  vtkDataArray* color = data ? data->GetArray(ColorArray) : nullptr;
  if (color && color->GetNumberOfComponents() < 3)
  {
    color = nullptr;
  }
  scale = color && color->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  return color;
}

/// An empty string when every point array of `data` has a tuple per point and every cell
/// array a tuple per cell (longer arrays are fine), else a one-line reason naming the
/// first short array. The filters check their input with it before reading any array,
/// so that a hand-made data set with a short array is refused, not read past its end.
inline std::string CheckArraySizes(vtkDataSet* data)
{
  if (!data)
  {
    return std::string();
  }
  struct Attributes
  {
    vtkFieldData* Data;
    vtkIdType Needed;
    const char* What;
  };
  const Attributes all[2] = { { data->GetPointData(), data->GetNumberOfPoints(), "point" },
    { data->GetCellData(), data->GetNumberOfCells(), "cell" } };
  for (const Attributes& a : all)
  {
    for (int i = 0; a.Data && i < a.Data->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = a.Data->GetAbstractArray(i);
      if (array && array->GetNumberOfTuples() < a.Needed)
      {
        const char* name = array->GetName();
        return std::string("the ") + a.What + " array '" + (name ? name : "(unnamed)") + "' has " +
          std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(a.Needed) +
          " " + a.What + "s";
      }
    }
  }
  return std::string();
}
}

#endif
