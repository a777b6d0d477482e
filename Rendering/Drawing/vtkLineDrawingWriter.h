// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineDrawingWriter
 * @brief   write illustrative line drawings as SVG, PDF, EPS, PNG or TIFF
 *
 * vtkLineDrawingWriter projects 3D polylines (typically the output of
 * vtkLineVisibilityFilter) through a vtkCamera onto an image of ImageSize pixels and
 * writes them to FileName; the format follows the file's extension: .svg, .pdf, .eps
 * (vector) or .png, .tif/.tiff (raster, anti-aliased, with DPI recorded).
 *
 * Point arrays read when present: Visible (cell array also accepted), ObjectId,
 * Width (stroke width: pixels for SVG and raster, points for PDF/EPS), Color (RGB in
 * [0,1], or 0-255 for unsigned char arrays), Saturation (blends the colour towards
 * white: 1 keeps it, 0 gives white, as in paper 000) and Opacity. A stroke whose width
 * varies is written as a filled outline (SVG has no variable stroke width); a stroke
 * whose colour varies is written in pieces of constant colour.
 *
 * SVG output has one layer (an Inkscape layer group) per object, named from the field
 * array ObjectNames, holding one sub-layer per visibility class: "hidden" (drawn first)
 * and "visible". Hidden lines are omitted (default), dashed or faint (HiddenLineMode).
 *
 * Lines whose field data has ImageSpace = 1 (the strokes of vtkLineStyleFilter) are
 * already in image coordinates and are drawn as they are (no camera needed); their
 * cell array LineEnd (0 butt) selects flat ends.
 *
 * The file is written under a temporary name in the same folder and renamed when
 * complete, so a failed write never leaves a partial file. On failure Write() sets
 * the error code and GetLastError() returns a one-line reason.
 */
#ifndef vtkLineDrawingWriter_h
#define vtkLineDrawingWriter_h

#include "vtkIllustrationDrawingModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkCamera;
class vtkPolyData;

class VTKILLUSTRATIONDRAWING_EXPORT vtkLineDrawingWriter : public vtkWriter
{
public:
  static vtkLineDrawingWriter* New();
  vtkTypeMacro(vtkLineDrawingWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Formats
  {
    UNKNOWN_FORMAT = 0,
    SVG = 1,
    PDF = 2,
    EPS = 3,
    PNG = 4,
    TIFF = 5
  };

  enum HiddenLineModes
  {
    HIDDEN_OMIT = 0,
    HIDDEN_DASHED = 1,
    HIDDEN_FAINT = 2
  };

  /// Format implied by a file name's extension (case-insensitive).
  static int GetFormatFromFileName(const char* fileName);

  ///@{
  /// The output file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The view camera (required).
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Output size in pixels. Default: 1024 x 1024. Range: 1 to 32768.
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Resolution in dots per inch: the physical size of the drawing is ImageSize / DPI.
  /// Default: 96. Range: [1, 10000].
  vtkSetClampMacro(DPI, double, 1.0, 10000.0);
  vtkGetMacro(DPI, double);
  ///@}

  ///@{
  /// Stroke width used when the lines carry no Width array. Default: 1.5.
  vtkSetClampMacro(LineWidth, double, 0.0, 1000.0);
  vtkGetMacro(LineWidth, double);
  ///@}

  ///@{
  /// Line colour used when the lines carry no Color array (RGB in [0,1]). Default: black.
  vtkSetVector3Macro(LineColor, double);
  vtkGetVector3Macro(LineColor, double);
  ///@}

  ///@{
  /// Background colour (RGB in [0,1]). Default: white.
  vtkSetVector3Macro(BackgroundColor, double);
  vtkGetVector3Macro(BackgroundColor, double);
  ///@}

  ///@{
  /// Leave the background transparent (SVG, PNG, TIFF). Default: off.
  vtkSetMacro(TransparentBackground, bool);
  vtkGetMacro(TransparentBackground, bool);
  vtkBooleanMacro(TransparentBackground, bool);
  ///@}

  ///@{
  /// How hidden lines are drawn: HIDDEN_OMIT, HIDDEN_DASHED or HIDDEN_FAINT.
  /// Default: HIDDEN_OMIT.
  vtkSetClampMacro(HiddenLineMode, int, HIDDEN_OMIT, HIDDEN_FAINT);
  vtkGetMacro(HiddenLineMode, int);
  ///@}

  /// Reason for the last failure, empty after a successful write.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Number of strokes (paths) written by the last write, visible and hidden.
  vtkGetMacro(NumberOfVisibleStrokes, vtkIdType);
  vtkGetMacro(NumberOfHiddenStrokes, vtkIdType);

  /// Includes the camera's modification time.
  vtkMTimeType GetMTime() override;

  vtkPolyData* GetInput();

protected:
  vtkLineDrawingWriter();
  ~vtkLineDrawingWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  vtkCamera* Camera = nullptr;
  int ImageSize[2] = { 1024, 1024 };
  double DPI = 96.0;
  double LineWidth = 1.5;
  double LineColor[3] = { 0.0, 0.0, 0.0 };
  double BackgroundColor[3] = { 1.0, 1.0, 1.0 };
  bool TransparentBackground = false;
  int HiddenLineMode = HIDDEN_OMIT;
  std::string LastError;
  vtkIdType NumberOfVisibleStrokes = 0;
  vtkIdType NumberOfHiddenStrokes = 0;

private:
  vtkLineDrawingWriter(const vtkLineDrawingWriter&) = delete;
  void operator=(const vtkLineDrawingWriter&) = delete;
  void Fail(const std::string& reason, unsigned long code);
};

#endif
