// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineDrawingWriter
 * @brief   write a line drawing as SVG, PDF, EPS, PNG or TIFF
 *
 * vtkLineDrawingWriter draws the strokes of vtkLineStyleFilter (polylines in image
 * coordinates, field array ImageSpace = 1) as they are, on a page of the view's
 * ImageSize pixels at its DPI (SetView), to FileName; the format follows the file's
 * extension: .svg, .pdf, .eps (vector) or .png, .tif/.tiff (raster, anti-aliased, with
 * the DPI recorded). It decides nothing about the look: widths, colours, dashes and
 * hidden lines come with the strokes.
 *
 * Point arrays read when present: Width (stroke width in output pixels; 1.5 without),
 * Color (RGB in [0,1], or 0-255 for unsigned char arrays; black without), Saturation
 * (blends the colour towards white: 1 keeps it, 0 gives white, as in paper 000) and
 * Opacity. Cell arrays: Visible, ObjectId, LineEnd (0: flat ends) and Dash (dash and
 * gap lengths; 0 0 for solid). A stroke whose width varies is written as a filled
 * outline (SVG has no variable stroke width); a stroke whose colour varies is written
 * in pieces of constant colour. PDF and EPS pages measure the same drawing in points
 * (ImageSize / DPI inches).
 *
 * SVG output has one layer (an Inkscape layer group) per object, named from the field
 * array ObjectNames, holding one sub-layer per visibility class: "hidden" (drawn first),
 * "through context" (Visible = 2: lines seen through a context object) and "visible".
 *
 * The file is written under a temporary name in the same folder and renamed when
 * complete, so a failed write never leaves a partial file. On failure Write() sets
 * the error code and GetLastError() returns a one-line reason.
 *
 * @sa vtkLineStyleFilter vtkIllustrationView
 */
#ifndef vtkLineDrawingWriter_h
#define vtkLineDrawingWriter_h

#include "vtkIllustrationDrawingModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkIllustrationView;
class vtkPolyData;

class VTKILLUSTRATIONDRAWING_EXPORT vtkLineDrawingWriter : public vtkWriter
{
public:
  static vtkLineDrawingWriter* New();
  vtkTypeMacro(vtkLineDrawingWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Write the drawing. Returns 1, or 0 with GetLastError() when nothing could be written,
  /// a stage upstream having failed included (VTK then skips the writer silently).
  int Write() override;

  enum Formats
  {
    UNKNOWN_FORMAT = 0,
    SVG = 1,
    PDF = 2,
    EPS = 3,
    PNG = 4,
    TIFF = 5
  };

  /// Format implied by a file name's extension (case-insensitive).
  static int GetFormatFromFileName(const char* fileName);

  /// Assemble raster frames (image files of one size, in order) into `path`: an animated
  /// GIF (looping), or an MP4 (H.264) or WebM (VP9) video encoded by `ffmpeg` from PATH,
  /// playing at `fps` frames per second; written under a temporary name and renamed when
  /// complete. Returns an empty string, or the reason it failed.
  VTK_WRAPEXCLUDE static std::string WriteAnimatedImage(
    const std::string& path, const std::vector<std::string>& frames, double fps);
  /// Whether WriteAnimatedImage can write `path` here (for a video: ffmpeg runs and has
  /// the encoder), asked before any frame is drawn. Returns an empty string, or why not.
  VTK_WRAPEXCLUDE static std::string CanWriteAnimatedImage(const std::string& path);

  ///@{
  /// The output file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The view (required): the page is its ImageSize pixels at its DPI.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// Background colour (RGB in [0,1]). Default: white.
  /// Non-finite values are refused (an error; the colour is kept).
  virtual void SetBackgroundColor(double r, double g, double b);
  virtual void SetBackgroundColor(const double rgb[3])
  {
    this->SetBackgroundColor(rgb[0], rgb[1], rgb[2]);
  }
  vtkGetVector3Macro(BackgroundColor, double);
  ///@}

  ///@{
  /// Leave the background transparent (SVG, PNG, TIFF). Default: off.
  vtkSetMacro(TransparentBackground, bool);
  vtkGetMacro(TransparentBackground, bool);
  vtkBooleanMacro(TransparentBackground, bool);
  ///@}

  /// Reason for the last failure, empty after a successful write.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Number of strokes (paths) written by the last write, visible and hidden.
  vtkGetMacro(NumberOfVisibleStrokes, vtkIdType);
  vtkGetMacro(NumberOfHiddenStrokes, vtkIdType);

  /// Includes the view's modification time.
  vtkMTimeType GetMTime() override;

  vtkPolyData* GetInput();

protected:
  vtkLineDrawingWriter();
  ~vtkLineDrawingWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  bool Reached = false; // WriteData ran in this Write()

  char* FileName = nullptr;
  vtkIllustrationView* View = nullptr;
  double BackgroundColor[3] = { 1.0, 1.0, 1.0 };
  bool TransparentBackground = false;
  std::string LastError;
  vtkIdType NumberOfVisibleStrokes = 0;
  vtkIdType NumberOfHiddenStrokes = 0;

private:
  vtkLineDrawingWriter(const vtkLineDrawingWriter&) = delete;
  void operator=(const vtkLineDrawingWriter&) = delete;
  void Fail(const std::string& reason, unsigned long code);
};

#endif
