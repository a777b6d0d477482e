// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineStyleFilter
 * @brief   the strokes of a drawing: line styles superposed on paths, hidden-line looks,
 *          all in image space
 *
 * Input: lines split by visibility (vtkLineVisibilityFilter, possibly followed by
 * vtkIllustrativeEffectFilter), with the point arrays PathId, PathParameter, Visible and
 * ObjectId (Width, Saturation, Opacity and Color are used when present) and the cell
 * arrays PathLength and Closed of the chainer.
 *
 * Objects that have a style (of their own, from an ancestor in the object hierarchy, or
 * the DefaultStyle) are drawn in it. Path reconstruction (paper 001, section 5.2): the
 * pieces of each path are joined back into the whole, unbroken path; the style is
 * applied to that path, indexed by PathParameter, and only then are the visible (and
 * hidden) intervals cut out. A path broken by an occluder therefore keeps its style:
 * the visible parts do not jump. The styled path is sampled at fixed steps of
 * PathParameter (SampleSpacing output units at the frame's scale) and at the path's own
 * vertices, so the same scene, view and frame give identical strokes. Objects without
 * any style are drawn as their lines are: each visibility piece projected as it is,
 * LineWidth wide (or the Width array) in LineColor (or the Color array).
 *
 * Styles are set per object (by name or ObjectId) and inherited through an object
 * hierarchy (SetObjectHierarchy): an object without a style of its own takes its parent's,
 * then the default style. Width, saturation and randomness factors and colours per
 * object are inherited the same way; width 0 makes an object vanish. Randomness moves control
 * vertices and path ends pseudo-randomly, seeded by object, path, stroke and Frame.
 * Effects can drive style parameters point by point: a Width array is the base width,
 * Saturation and Color pass through, and a Randomness point array (output units)
 * replaces the object's randomness e0 along the path; a StyleMorph point array sets
 * the morph weight of objects that have a morph target (its mean over each path: the
 * style of a path is one morph, computed at 1/64 steps of the weight).
 *
 * An OVERSHOOT line end runs past the path by the style's Overshoot, at most a quarter of
 * the path's image length; paths shorter than MinimumPathLength are left out.
 *
 * Hidden lines (Visible = 0) are drawn or not, and how, here and only here
 * (HiddenLineMode, or an object's own): omitted, dashed (each hidden stroke gets a Dash
 * pattern of 3 and 2 times its mean width, at least 3 and 2 output units), faint
 * (opacity x 0.35, width x 0.75) or both; HiddenWidthFactor scales their width. Lines
 * seen through a context object (Visible = 2) are visible, drawn with their opacity and
 * width scaled by ThroughContextOpacity and ThroughContextWidthFactor.
 *
 * Output: stroke polylines in image coordinates of the view (x right, y down, z = 0,
 * pixels of its ImageSize), with point arrays PathId, StrokeIndex, ObjectId, Visible (the
 * class of the input: 0, 1 or 2),
 * Width, Color, Saturation and Opacity (Saturation and Opacity when they vary) and cell
 * arrays PathId, StrokeIndex, ObjectId, Visible, LineEnd (the style's
 * vtkLineStyle::LineEnds value) and Dash (dash and gap in output units, 0 0 for solid);
 * field data ImageSpace (1), ImageSize and DPI (the view's page, which a writer without
 * a view of its own draws on) and ObjectNames. vtkLineDrawingWriter draws them as they
 * are. Attributes keep float precision.
 */
#ifndef vtkLineStyleFilter_h
#define vtkLineStyleFilter_h

#include "vtkIllustrationParameters.h"        // for vtkIllustration::ParameterTable
#include "vtkIllustrationSetters.h"           // for SetClamped, SetFinite
#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkLineStyle.h"                     // for vtkSmartPointer<vtkLineStyle>
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <map>    // for std::map
#include <set>    // for std::set
#include <string> // for std::string

class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkStringArray;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkLineStyleFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkLineStyleFilter* New();
  vtkTypeMacro(vtkLineStyleFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How hidden lines are drawn.
  enum HiddenLineModes
  {
    HIDDEN_OMIT = 0,
    HIDDEN_DASHED = 1,
    HIDDEN_FAINT = 2,
    HIDDEN_DASHED_FAINT = 3 ///< dashed and faint together
  };

  ///@{
  /// The view (required): camera and image size of the strokes.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// Frame number, part of the randomness seed. Default: 0.
  vtkSetMacro(Frame, int);
  vtkGetMacro(Frame, int);
  ///@}

  ///@{
  /// Style of objects without one of their own (and no styled ancestor). Default: none
  /// (such objects are drawn as their lines are).
  virtual void SetDefaultStyle(vtkLineStyle* style);
  vtkLineStyle* GetDefaultStyle() { return this->DefaultStyle; }
  ///@}

  ///@{
  /// Width (output units) and colour (RGB in [0, 1]) of the lines of objects drawn
  /// without a style, where the lines carry no Width or Color. Default: 1.5, black.
  /// Non-finite values are refused (an error; the setting is kept).
  virtual void SetLineWidth(double width);
  vtkGetMacro(LineWidth, double);
  virtual void SetLineColor(double r, double g, double b);
  virtual void SetLineColor(const double rgb[3]) { this->SetLineColor(rgb[0], rgb[1], rgb[2]); }
  vtkGetVector3Macro(LineColor, double);
  ///@}

  ///@{
  /// Per-object settings, by object name (ObjectNames) or id; inherited by children.
  void SetObjectStyle(const char* object, vtkLineStyle* style);
  void SetObjectWidth(const char* object, double factor);
  void SetObjectSaturation(const char* object, double factor);
  void SetObjectRandomness(const char* object, double e0);
  /// The colour (RGB, each clamped to [0, 1]; non-finite values are an error) of the
  /// object's lines in place of its style's colour or LineColor, e.g. a glTF material's
  /// base colour. A Color point array (from an effect) still takes precedence.
  void SetObjectColor(const char* object, double r, double g, double b);
  /// Style morphing: draw the object in its style morphed towards `target` by `weight`
  /// in [0, 1] (vtkLineStyle::Morph; both styles must share their interpolation).
  void SetObjectMorph(const char* object, vtkLineStyle* target, double weight);
  /// The morph weight alone (the object keeps its morph target).
  void SetObjectMorphWeight(const char* object, double weight);
  /// How the object's hidden lines are drawn (HIDDEN_OMIT, ..., HIDDEN_DASHED_FAINT) in
  /// place of HiddenLineMode; -1 removes the setting.
  void SetObjectHiddenLineMode(const char* object, int mode);
  void RemoveAllObjectSettings();
  /// Remove one kind of setting from every object (the others are kept): for callers
  /// that set each kind as a list of its own, as ParaView's properties do.
  void RemoveAllObjectWidths();
  void RemoveAllObjectSaturations();
  void RemoveAllObjectColors();
  void RemoveAllObjectHiddenLineModes();
  ///@}

  ///@{
  /// The objects that have settings, and their own settings (not inherited): null or -1
  /// where an object has none.
  int GetNumberOfObjectSettings() const { return static_cast<int>(this->Objects.size()); }
  const char* GetObjectSettingsName(int i) const;
  vtkLineStyle* GetObjectStyle(const char* object) const;
  double GetObjectWidth(const char* object) const;
  double GetObjectSaturation(const char* object) const;
  double GetObjectRandomness(const char* object) const;
  vtkLineStyle* GetObjectMorphTarget(const char* object) const;
  double GetObjectMorphWeight(const char* object) const;
  /// False (rgb untouched) when the object has no colour of its own.
  bool GetObjectColor(const char* object, double rgb[3]) const;
  int GetObjectHiddenLineMode(const char* object) const;
  ///@}

  /// The filter's own parameters in scene documents ("strokes" section): hidden
  /// (omit, dashed, faint, dashed_faint), hidden_width, through_context_opacity,
  /// through_context_width, line_width, line_color, sample_spacing, minimum_path_length.
  VTK_WRAPEXCLUDE static void GetParameters(vtkIllustration::ParameterTable& table);

  /// The per-object settings in scene documents ("objects" section; the node is the
  /// object's name): width (>= 0), saturation ([0, 1]), randomness (>= 0), morph_weight
  /// ([0, 1]), color (3 numbers in [0, 1]), hidden (omit, dashed, faint); each stored
  /// when the object has it.
  VTK_WRAPEXCLUDE static void GetObjectParameters(vtkIllustration::ParameterTable& table);

  ///@{
  /// The object hierarchy through which settings are inherited. Default: none (every
  /// object a root).
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* h);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  ///@{
  /// How hidden lines (Visible = 0) are drawn: HIDDEN_OMIT, HIDDEN_DASHED, HIDDEN_FAINT
  /// or HIDDEN_DASHED_FAINT. Default: HIDDEN_OMIT.
  vtkSetClampMacro(HiddenLineMode, int, HIDDEN_OMIT, HIDDEN_DASHED_FAINT);
  vtkGetMacro(HiddenLineMode, int);
  ///@}

  ///@{
  /// Hidden strokes are this many times as wide as the visible ones would be (after a
  /// faint look's own x0.75): dashed hidden lines need not be as heavy as visible ones.
  /// Default: 1. Range: [0, 10].
  virtual void SetHiddenWidthFactor(double value)
  {
    vtkIllustration::SetClamped(
      this, "HiddenWidthFactor", this->HiddenWidthFactor, value, 0.0, 10.0);
  }
  vtkGetMacro(HiddenWidthFactor, double);
  ///@}

  ///@{
  /// Lines seen through a context object of another object (Visible = 2, see
  /// vtkLineVisibilityFilter): their opacity and width are these many times those of
  /// plainly visible lines, so bones seen through a glass-like skin can be drawn lighter
  /// than the parts outside it. Defaults: 1 and 1 (drawn as visible). Ranges: [0, 1] and
  /// [0, 10].
  virtual void SetThroughContextOpacity(double value)
  {
    vtkIllustration::SetClamped(
      this, "ThroughContextOpacity", this->ThroughContextOpacity, value, 0.0, 1.0);
  }
  vtkGetMacro(ThroughContextOpacity, double);
  virtual void SetThroughContextWidthFactor(double value)
  {
    vtkIllustration::SetClamped(
      this, "ThroughContextWidthFactor", this->ThroughContextWidthFactor, value, 0.0, 10.0);
  }
  vtkGetMacro(ThroughContextWidthFactor, double);
  ///@}

  ///@{
  /// Step between samples of a styled path, in output units. Default: 1.5.
  /// Range: [0.1, 100].
  virtual void SetSampleSpacing(double value)
  {
    vtkIllustration::SetClamped(this, "SampleSpacing", this->SampleSpacing, value, 0.1, 100.0);
  }
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// Paths whose image (all their pieces, hidden ones too) is shorter than this, in output
  /// units, are not drawn: the specks that scanner noise leaves. Default: 0 (every path).
  /// Range: [0, 1e6]. GetNumberOfDroppedPaths: how many the last execution left out.
  virtual void SetMinimumPathLength(double value)
  {
    vtkIllustration::SetClamped(
      this, "MinimumPathLength", this->MinimumPathLength, value, 0.0, 1e6);
  }
  vtkGetMacro(MinimumPathLength, double);
  vtkGetMacro(NumberOfDroppedPaths, vtkIdType);
  ///@}

  /// Includes the view, the object hierarchy, the default style and every object style.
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
    double MorphWeight = -1;                // < 0: inherit
    double Color[3] = { -1.0, -1.0, -1.0 }; // < 0: inherit
    int HiddenMode = -1;                    // < 0: inherit
  };

  vtkIllustrationView* View = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  int Frame = 0;
  vtkSmartPointer<vtkLineStyle> DefaultStyle;
  std::map<std::string, ObjectSettings> Objects;
  int HiddenLineMode = HIDDEN_OMIT;
  double HiddenWidthFactor = 1.0;
  double ThroughContextOpacity = 1.0;
  double ThroughContextWidthFactor = 1.0;
  double LineWidth = 1.5;
  double LineColor[3] = { 0.0, 0.0, 0.0 };
  double SampleSpacing = 1.5;
  double MinimumPathLength = 0.0;
  vtkIdType NumberOfDroppedPaths = 0;

private:
  // Set an object's setting, Modified() only when it changes.
  template <typename T>
  void AssignObjectSetting(T& setting, const T& value)
  {
    if (!(setting == value))
    {
      setting = value;
      this->Modified();
    }
  }

  // Whether any object can have a style (a default one, or an object's own).
  bool HasStyles() const;

  // The settings of an object after inheritance through the hierarchy (style null: the
  // lines as they are).
  void ResolveObject(int object, vtkStringArray* names, vtkLineStyle*& style, double& width,
    double& saturation, double& randomness, vtkLineStyle*& morphTarget, double& morphWeight,
    double color[3], int& hiddenMode) const;

  // Warns, once a name, of the per-object settings whose name is neither an object of
  // the scene (`names`), an object's number, nor a node of the hierarchy: they apply to
  // nothing (a misspelling, an object that is not in the scene).
  void WarnUnmatchedObjectSettings(vtkStringArray* names);
  std::set<std::string> UnmatchedWarned;

  vtkLineStyleFilter(const vtkLineStyleFilter&) = delete;
  void operator=(const vtkLineStyleFilter&) = delete;
};

#endif
