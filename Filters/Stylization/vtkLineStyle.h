// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineStyle
 * @brief   a line style: a parametric deviation from a path (paper 001, section 4.1)
 *
 * A drawn line is its path plus a style. The style is a function v(s) of the style
 * parameter s in [0, 1], given by control vertices (s_i, v_i) and an interpolation:
 * - POLYLINE: straight segments through the control vertices;
 * - BSPLINE: a uniform cubic B-spline function over the control values v_i (their s_i
 *   are taken as evenly spaced): C2, inside the control values' convex hull, through
 *   the first and last value on open paths;
 * - CHORDAL_SPLINE: an interpolating C1 cubic through every (s_i, v_i) whose tangents
 *   come from the chord lengths between neighbouring vertices (Bessel tangents).
 * v is a deviation perpendicular to the projected path, in output units (pixels at the
 * view's DPI, in every format) times Amplitude. The style is indexed by the path's own parameter
 * (PathParameter), so it sticks to the model: STRETCH maps the whole path to s in
 * [0, 1]; REPEAT repeats the style every Period output units. On closed paths the
 * style is cyclic and seamless (REPEAT fits a whole number of periods).
 *
 * Further attributes: NumberOfStrokes drawn side by side StrokeSpacing apart (each
 * shifted by StrokePhase in s, so they differ), a calligraphic tool (ToolAngle, with
 * Calligraphy mixing in |sin(direction - angle)| into the width), line ends (BUTT,
 * ROUND, TAPERED over TaperLength, OVERSHOOT by Overshoot), a dash pattern, the stroke
 * Width and Color, and Randomness e0: control vertices and path ends move within e0
 * output units, pseudo-randomly but reproducibly (seeded by object, path and frame;
 * e0 = 0 is fully coherent). A hand's look that stays the same in every frame:
 * Irregularity (a smooth non-periodic deviation), Pressure (width that swells and thins)
 * and EndVariation (strokes that start and end at slightly different places), seeded by
 * object, path and stroke only.
 *
 * NewNamedStyle() makes the library styles "clean", "sketchy", "pen", "calligraphic"
 * and "dashed"; Morph() interpolates two styles.
 *
 * @sa vtkLineStyleFilter
 */
#ifndef vtkLineStyle_h
#define vtkLineStyle_h

#include "vtkIllustrationParameters.h"        // for vtkIllustration::ParameterTable
#include "vtkIllustrationSetters.h"           // for SetClamped, SetFinite
#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE, VTK_NEWINSTANCE

#include <vector> // for std::vector

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkLineStyle : public vtkObject
{
public:
  static vtkLineStyle* New();
  vtkTypeMacro(vtkLineStyle, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Interpolations
  {
    POLYLINE = 0,
    BSPLINE = 1,
    CHORDAL_SPLINE = 2
  };
  enum Mappings
  {
    STRETCH = 0,
    REPEAT = 1
  };
  enum LineEnds
  {
    BUTT = 0,
    ROUND = 1,
    TAPERED = 2,
    OVERSHOOT = 3
  };

  /// A library style: "clean", "sketchy", "pen", "calligraphic" or "dashed"; nullptr
  /// for an unknown name. The caller owns the result.
  VTK_NEWINSTANCE static vtkLineStyle* NewNamedStyle(const char* name);
  /// The library's names, comma separated.
  static const char* GetNamedStyles();

  /// Interpolate from `source` (weight 0) to `target` (weight 1). Both must use the same
  /// interpolation (nullptr otherwise, with the reason in GetLastMorphError()); the one
  /// with fewer control vertices gets spare vertices inserted on its own curve. Weight
  /// 0 and 1 give exact copies. The caller owns the result.
  VTK_NEWINSTANCE static vtkLineStyle* Morph(
    vtkLineStyle* source, vtkLineStyle* target, double weight);
  static const char* GetLastMorphError();

  /// Copy every parameter of another style.
  void DeepCopy(vtkLineStyle* other);

  /// The style's parameters in scene documents (all but the control vertices):
  /// interpolation, mapping, period, amplitude, strokes, stroke_spacing, stroke_phase,
  /// tool_angle, calligraphy, line_end, taper_length, overshoot, dash, width, color,
  /// randomness, irregularity, pressure, end_variation, with the ranges their setters
  /// accept.
  VTK_WRAPEXCLUDE static void GetParameters(vtkIllustration::ParameterTable& table);

  ///@{
  /// Control vertices (s in [0, 1], v in output units). Kept sorted by s.
  void AddControlVertex(double s, double v);
  void RemoveAllControlVertices();
  int GetNumberOfControlVertices() const { return static_cast<int>(this->S.size()); }
  void GetControlVertex(int i, double cv[2]) const;
  ///@}

  ///@{
  /// Interpolation method. Default: POLYLINE.
  vtkSetClampMacro(Interpolation, int, POLYLINE, CHORDAL_SPLINE);
  vtkGetMacro(Interpolation, int);
  ///@}

  ///@{
  /// STRETCH (once over the path) or REPEAT (every Period). Default: REPEAT.
  vtkSetClampMacro(Mapping, int, STRETCH, REPEAT);
  vtkGetMacro(Mapping, int);
  ///@}

  ///@{
  /// Length of one repetition, in output units. Default: 60. Range: > 0.
  virtual void SetPeriod(double value)
  {
    vtkIllustration::SetClamped(this, "Period", this->Period, value, 1e-3, 1e6);
  }
  vtkGetMacro(Period, double);
  ///@}

  ///@{
  /// Scale of the deviations. Default: 1. Range: [-1e4, 1e4].
  virtual void SetAmplitude(double value)
  {
    vtkIllustration::SetClamped(this, "Amplitude", this->Amplitude, value, -1e4, 1e4);
  }
  vtkGetMacro(Amplitude, double);
  ///@}

  ///@{
  /// Strokes forming the line. Default: 1. Range: [1, 16].
  vtkSetClampMacro(NumberOfStrokes, int, 1, 16);
  vtkGetMacro(NumberOfStrokes, int);
  ///@}

  ///@{
  /// Distance between neighbouring strokes, output units. Default: 1.5.
  virtual void SetStrokeSpacing(double value)
  {
    vtkIllustration::SetClamped(this, "StrokeSpacing", this->StrokeSpacing, value, 0.0, 1000.0);
  }
  vtkGetMacro(StrokeSpacing, double);
  ///@}

  ///@{
  /// Shift in s of each further stroke's style. Default: 0.37. Range: [-1e3, 1e3].
  virtual void SetStrokePhase(double value)
  {
    vtkIllustration::SetClamped(this, "StrokePhase", this->StrokePhase, value, -1e3, 1e3);
  }
  vtkGetMacro(StrokePhase, double);
  ///@}

  ///@{
  /// Angle of the drawing tool in degrees (0: a horizontal nib). Default: 45.
  /// Range: [-1e6, 1e6].
  virtual void SetToolAngle(double value)
  {
    vtkIllustration::SetClamped(this, "ToolAngle", this->ToolAngle, value, -1e6, 1e6);
  }
  vtkGetMacro(ToolAngle, double);
  ///@}

  ///@{
  /// How much the tool angle thins the stroke: width factor
  /// (1 - c) + c |sin(direction - ToolAngle)|. Default: 0 (round tool). Range: [0, 1].
  virtual void SetCalligraphy(double value)
  {
    vtkIllustration::SetClamped(this, "Calligraphy", this->Calligraphy, value, 0.0, 1.0);
  }
  vtkGetMacro(Calligraphy, double);
  ///@}

  ///@{
  /// Look of the ends of a path. Default: ROUND.
  vtkSetClampMacro(LineEnd, int, BUTT, OVERSHOOT);
  vtkGetMacro(LineEnd, int);
  ///@}

  ///@{
  /// Length of a taper (TAPERED), output units. Default: 12.
  virtual void SetTaperLength(double value)
  {
    vtkIllustration::SetClamped(this, "TaperLength", this->TaperLength, value, 0.0, 1e6);
  }
  vtkGetMacro(TaperLength, double);
  ///@}

  ///@{
  /// How far an OVERSHOOT end runs past the path, output units. Default: 4.
  virtual void SetOvershoot(double value)
  {
    vtkIllustration::SetClamped(this, "Overshoot", this->Overshoot, value, 0.0, 1e6);
  }
  vtkGetMacro(Overshoot, double);
  ///@}

  ///@{
  /// Dash and gap lengths in output units, measured along the path so that dashes stay
  /// on the model. Default: 0, 0 (solid: either 0). Range: [0, 1e6]; a dash or gap below
  /// 0.25 output units is drawn 0.25 long.
  virtual void SetDash(double v0, double v1)
  {
    const double v[2] = { v0, v1 };
    this->SetDash(v);
  }
  virtual void SetDash(const double v[2])
  {
    const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]);
    const double c[2] = { finite ? std::min(1e6, std::max(0.0, v[0])) : v[0],
      finite ? std::min(1e6, std::max(0.0, v[1])) : v[1] };
    vtkIllustration::SetFinite(this, "Dash", this->Dash, c, 2); // refuses non-finite values
  }
  vtkGetVector2Macro(Dash, double);
  ///@}

  ///@{
  /// Stroke width in output units, used where the lines carry no Width. Default: 1.5.
  virtual void SetWidth(double value)
  {
    vtkIllustration::SetClamped(this, "Width", this->Width, value, 0.0, 1000.0);
  }
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /// Stroke colour, RGB in [0, 1]. Default: black.
  virtual void SetColor(double v0, double v1, double v2)
  {
    const double v[3] = { v0, v1, v2 };
    this->SetColor(v);
  }
  virtual void SetColor(const double v[3])
  {
    vtkIllustration::SetFinite(this, "Color", this->Color, v, 3);
  }
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /// Randomness e0 in output units. Default: 0 (fully coherent). Range: >= 0.
  virtual void SetRandomness(double value)
  {
    vtkIllustration::SetClamped(this, "Randomness", this->Randomness, value, 0.0, 1e6);
  }
  vtkGetMacro(Randomness, double);
  ///@}

  ///@{
  /// The hand's own unsteadiness, which does not change from frame to frame (unlike
  /// Randomness): a smooth, non-periodic deviation of at most this many output units
  /// added to the style's, different for every path and stroke, so that a repeating
  /// style does not read as a regular pattern and the strokes of one line do not run
  /// parallel. Its wavelengths follow the Period, and like a repeating style it is
  /// measured at the view's scale (a zoom rescales it). Default: 0. Range: [0, 1e4].
  virtual void SetIrregularity(double value)
  {
    vtkIllustration::SetClamped(this, "Irregularity", this->Irregularity, value, 0.0, 1e4);
  }
  vtkGetMacro(Irregularity, double);
  ///@}

  ///@{
  /// Pressure-like width variation: the width swells and thins smoothly along each
  /// stroke by at most 45 % of Pressure, and an open path's stroke starts and ends
  /// lighter, as a pen set down and lifted. Coherent from frame to frame. Default: 0
  /// (constant width). Range: [0, 1].
  virtual void SetPressure(double value)
  {
    vtkIllustration::SetClamped(this, "Pressure", this->Pressure, value, 0.0, 1.0);
  }
  vtkGetMacro(Pressure, double);
  ///@}

  ///@{
  /// Each stroke of an open path starts and ends up to this many output units before or
  /// after where the line end puts it (the path's end, or Overshoot past it): some short
  /// of the path's ends (at most a quarter of its image length) and some past them,
  /// differently for every path and stroke but the same in every frame: the strokes of
  /// a hand drawing do not all meet at the corners. Default: 0. Range: [0, 1e4].
  virtual void SetEndVariation(double value)
  {
    vtkIllustration::SetClamped(this, "EndVariation", this->EndVariation, value, 0.0, 1e4);
  }
  vtkGetMacro(EndVariation, double);
  ///@}

  /// v(s) (before Amplitude) for this style's control vertices.
  double Evaluate(double s, bool cyclic) const;

  /// v(s) for given control vertices and interpolation (the morphing and randomness
  /// paths use it with altered values).
  VTK_WRAPEXCLUDE static double EvaluateValues(const std::vector<double>& s,
    const std::vector<double>& v, int interpolation, double t, bool cyclic);

  /// The control vertices, for the stroke filter.
  VTK_WRAPEXCLUDE const std::vector<double>& GetS() const { return this->S; }
  VTK_WRAPEXCLUDE const std::vector<double>& GetV() const { return this->V; }

protected:
  vtkLineStyle() = default;
  ~vtkLineStyle() override = default;

  std::vector<double> S, V;
  int Interpolation = POLYLINE;
  int Mapping = REPEAT;
  double Period = 60.0;
  double Amplitude = 1.0;
  int NumberOfStrokes = 1;
  double StrokeSpacing = 1.5;
  double StrokePhase = 0.37;
  double ToolAngle = 45.0;
  double Calligraphy = 0.0;
  int LineEnd = ROUND;
  double TaperLength = 12.0;
  double Overshoot = 4.0;
  double Dash[2] = { 0.0, 0.0 };
  double Width = 1.5;
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Randomness = 0.0;
  double Irregularity = 0.0;
  double Pressure = 0.0;
  double EndVariation = 0.0;

private:
  vtkLineStyle(const vtkLineStyle&) = delete;
  void operator=(const vtkLineStyle&) = delete;
};

#endif
