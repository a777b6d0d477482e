// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineStyleFilter
 * @brief   superpose line styles on paths: frame-coherent strokes in image space
 *
 * Input: lines split by visibility (vtkLineVisibilityFilter, possibly followed by
 * vtkIllustrativeEffectFilter), with the point arrays PathId, PathParameter, Visible and
 * ObjectId (Width, Saturation, Opacity and Color are used when present) and the cell
 * arrays PathLength and Closed of the chainer.
 *
 * Path reconstruction (paper 001, section 5.2): the pieces of each path are joined back
 * into the whole, unbroken path; the style is applied to that path, indexed by
 * PathParameter, and only then are the visible (and, with IncludeHidden, the hidden)
 * intervals cut out. A path broken by an occluder therefore keeps its style: the visible
 * parts do not jump. The styled path is sampled at fixed steps of PathParameter
 * (SampleSpacing output units at the frame's scale) and at the path's own vertices, so
 * the same scene, camera and frame give identical strokes.
 *
 * Styles are set per object (by name or ObjectId) and inherited through an object
 * hierarchy (SetObjectHierarchy): an object without a style of its own takes its parent's,
 * then the default style. Width, saturation and randomness factors per object are
 * inherited the same way; width 0 makes an object vanish. Randomness moves control
 * vertices and path ends pseudo-randomly, seeded by object, path, stroke and Frame.
 * Effects can drive style parameters point by point: a Width array is the base width,
 * Saturation and Color pass through, and a Randomness point array (output units)
 * replaces the object's randomness e0 along the path; a StyleMorph point array sets
 * the morph weight of objects that have a morph target (its mean over each path: the
 * style of a path is one morph, computed at 1/64 steps of the weight).
 *
 * Output: stroke polylines in image coordinates (x right, y down, z = 0, pixels of
 * ImageSize), with point arrays PathId, StrokeIndex, ObjectId, Visible, Width, Color,
 * Saturation and Opacity (when the input has them) and cell arrays PathId, StrokeIndex,
 * ObjectId, Visible and LineEnd (the style's vtkLineStyle::LineEnds value); field data ImageSpace (1), ImageSize and ObjectNames.
 * vtkLineDrawingWriter draws them as they are, without projecting again.
 */
#ifndef vtkLineStyleFilter_h
#define vtkLineStyleFilter_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkLineStyle.h"         // for vtkSmartPointer<vtkLineStyle>
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <map>    // for std::map
#include <string> // for std::string

class vtkCamera;


class vtkIllustrationObjectHierarchy;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkLineStyleFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkLineStyleFilter* New();
  vtkTypeMacro(vtkLineStyleFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The view camera (required) and the image size in pixels. Default size: 1024 x 1024.
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Frame number, part of the randomness seed. Default: 0.
  vtkSetMacro(Frame, int);
  vtkGetMacro(Frame, int);
  ///@}

  ///@{
  /// Style of objects without one of their own (and no styled ancestor). Default: a
  /// "clean" style.
  virtual void SetDefaultStyle(vtkLineStyle* style);
  vtkLineStyle* GetDefaultStyle() { return this->DefaultStyle; }
  ///@}

  ///@{
  /// Per-object settings, by object name (ObjectNames) or id; inherited by children.
  void SetObjectStyle(const char* object, vtkLineStyle* style);
  void SetObjectWidth(const char* object, double factor);
  void SetObjectSaturation(const char* object, double factor);
  void SetObjectRandomness(const char* object, double e0);
  /// Style morphing: draw the object in its style morphed towards `target` by `weight`
  /// in [0, 1] (vtkLineStyle::Morph; both styles must share their interpolation).
  void SetObjectMorph(const char* object, vtkLineStyle* target, double weight);
  void RemoveAllObjectSettings();
  ///@}

  ///@{
  /// The object hierarchy through which settings are inherited. Default: none (every
  /// object a root).
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* h);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  ///@{
  /// Also style the hidden intervals (Visible = 0), for dashed or faint hidden lines.
  /// Default: on.
  vtkSetMacro(IncludeHidden, bool);
  vtkGetMacro(IncludeHidden, bool);
  vtkBooleanMacro(IncludeHidden, bool);
  ///@}

  ///@{
  /// Step between samples of a styled path, in output units. Default: 1.5.
  /// Range: [0.1, 100].
  vtkSetClampMacro(SampleSpacing, double, 0.1, 100.0);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  /// Output units per world unit at the camera's focal distance: the frame's scale.
  static double PixelsPerWorldUnit(vtkCamera* camera, int imageHeight);

  /// Includes the camera, the default style and every object style.
  vtkMTimeType GetMTime() override;

protected:
  vtkLineStyleFilter();
  ~vtkLineStyleFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  struct ObjectSettings
  {
    vtkSmartPointer<vtkLineStyle> Style;
    double Width = -1;      // < 0: inherit
    double Saturation = -1; // < 0: inherit
    double Randomness = -1; // < 0: inherit
    vtkSmartPointer<vtkLineStyle> MorphTarget;
    double MorphWeight = -1; // < 0: inherit
  };

  vtkCamera* Camera = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  int ImageSize[2] = { 1024, 1024 };
  int Frame = 0;
  vtkSmartPointer<vtkLineStyle> DefaultStyle;
  std::map<std::string, ObjectSettings> Objects;
  bool IncludeHidden = true;
  double SampleSpacing = 1.5;

private:
  vtkLineStyleFilter(const vtkLineStyleFilter&) = delete;
  void operator=(const vtkLineStyleFilter&) = delete;
};

#endif
