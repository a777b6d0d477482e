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
#include "vtkIllustrationParameters.h"    // for ParameterTable
#include "vtkIllustrationSetters.h"       // for SetClamped
#include "vtkWriter.h"

#include <array>  // for std::array
#include <map>    // for std::map
#include <set>    // for std::set
#include <string> // for std::string
#include <vector> // for std::vector

class vtkIllustrationView;
class vtkPolyData;
namespace vtkLineDrawing
{
struct Label;
struct LabelOptions;
}

class vtkMultiProcessController;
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
  /// The view: the page is its ImageSize pixels at its DPI. Default: none, and then the
  /// page the strokes were made for (the field arrays ImageSize and DPI that
  /// vtkLineStyleFilter writes; without them, an error).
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

  /// Where labels go: beside the drawing on the side nearer each anchor, or all on one.
  enum LabelSides
  {
    LABELS_AUTO = 0,
    LABELS_LEFT = 1,
    LABELS_RIGHT = 2
  };

  ///@{
  /// A label layer (SVG: a layer named "labels", editable text; PDF, EPS and raster
  /// through Cairo's text): one label per object (or per label object, when any are
  /// given) that has visible strokes, in a column beside the drawing, with a leader
  /// line to an anchor on a visible stroke of the object: the one nearest the mean of
  /// its visible stroke points or, frame after frame, nearest its anchor in the frame
  /// before (see ResetLabelHistory). No two labels overlap (a column too tall for the
  /// page gets a smaller font) and no two leaders cross. The text is the object's label text, or
  /// its name without a leading number, underscores as spaces ("11_left_caudate_nucleus": "left
  /// caudate nucleus"). Default: off.
  vtkSetMacro(Labels, bool);
  vtkGetMacro(Labels, bool);
  vtkBooleanMacro(Labels, bool);
  ///@}

  ///@{
  /// The objects (by name) to label; none: every object.
  void AddLabelObject(const char* name);
  void RemoveAllLabelObjects();
  int GetNumberOfLabelObjects() const { return static_cast<int>(this->LabelObjects.size()); }
  bool IsLabelObject(const char* name) const { return name && this->LabelObjects.count(name) > 0; }
  /// The i-th label object, in name order; null out of range.
  const char* GetLabelObject(int i) const;
  ///@}

  ///@{
  /// The text of an object's label (empty or null removes it); null when none is set.
  void SetObjectLabelText(const char* object, const char* text);
  const char* GetObjectLabelText(const char* object) const
  {
    const auto it = this->LabelTexts.find(object ? object : "");
    return it == this->LabelTexts.end() ? nullptr : it->second.c_str();
  }
  /// The objects with a label text, in name order: their number, and the i-th one's name
  /// (null out of range).
  int GetNumberOfObjectLabelTexts() const { return static_cast<int>(this->LabelTexts.size()); }
  void RemoveAllObjectLabelTexts();
  const char* GetObjectLabelTextObject(int i) const;
  ///@}

  ///@{
  /// Label font size in output units (pixels at the DPI). Default: 12. Range: [1, 1000].
  virtual void SetLabelFontSize(double value)
  {
    vtkIllustration::SetClamped(this, "LabelFontSize", this->LabelFontSize, value, 1.0, 1000.0);
  }
  vtkGetMacro(LabelFontSize, double);
  ///@}

  ///@{
  /// Label font family (Cairo's, and SVG's font-family). Default: "sans-serif".
  void SetLabelFont(const char* family);
  const char* GetLabelFont() const { return this->LabelFont.c_str(); }
  ///@}

  ///@{
  /// LABELS_AUTO, LABELS_LEFT or LABELS_RIGHT. Default: LABELS_AUTO.
  vtkSetClampMacro(LabelSide, int, LABELS_AUTO, LABELS_RIGHT);
  vtkGetMacro(LabelSide, int);
  ///@}

  /// Labels drawn by the last write.
  vtkGetMacro(NumberOfLabels, int);

  ///@{
  /// Colour of labels and leaders, RGB in [0, 1]. Default: black on a light background,
  /// white on a dark one (whatever is set here is used as it is once set).
  virtual void SetLabelColor(double r, double g, double b);
  void SetLabelColor(const double rgb[3]) { this->SetLabelColor(rgb[0], rgb[1], rgb[2]); }
  /// False until a colour is set: the labels then take theirs from the background.
  bool GetLabelColorIsSet() const { return this->LabelColor[0] >= 0.0; }
  /// The colour set, or black or white as the background makes it.
  void GetLabelColor(double rgb[3]) const;
  ///@}

  /// The label settings a scene document stores ("labels" section: "side", "size",
  /// "color"; the font and which objects are labelled are not numbers and are read by
  /// the scene reader itself). C++ only.
  VTK_WRAPEXCLUDE static void GetLabelParameters(vtkIllustration::ParameterTable& table);

  /// Forget the anchors of the last write. A writer that draws the frames of an
  /// animation in order keeps each anchor near its place in the frame before (where the
  /// object's visible strokes pass within two font sizes of it), so labels do not jump;
  /// call this before drawing frames that do not follow one another.
  void ResetLabelHistory() { this->LabelAnchors.clear(); }

  /// Place the labels of the input's strokes as a write would, without writing: their
  /// anchors become the history the next write follows (an animation resumed after
  /// frames already on disk places its labels as a whole run would). Returns the number of
  /// labels (0 with labels off), or -1 with GetLastError() when the strokes cannot be had.
  int UpdateLabelHistory();

  /// The labels of `strokes` on a page of `size` pixels as these settings place them,
  /// after `anchors` (the last frame's, by ObjectId; replaced by these labels'), and in
  /// `options` how the back ends draw them; `background` (RGB), when given, picks the
  /// default label colour in place of BackgroundColor. None with labels off. What a
  /// write does, for vtkLineDrawingMapper, which shows a window's labels by a writer's
  /// settings. C++ only.
  VTK_WRAPEXCLUDE std::vector<vtkLineDrawing::Label> PlaceLabels(vtkPolyData* strokes,
    const std::vector<std::string>& names, const int size[2],
    std::map<int, std::array<double, 2>>& anchors, vtkLineDrawing::LabelOptions& options,
    const double* background = nullptr);

  /// Reason for the last failure, empty after a successful write.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Number of strokes (paths) written by the last write, visible and hidden.
  vtkGetMacro(NumberOfVisibleStrokes, vtkIdType);
  vtkGetMacro(NumberOfHiddenStrokes, vtkIdType);

  /// Includes the view's modification time.
  vtkMTimeType GetMTime() override;

  vtkPolyData* GetInput();

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, process 0 holds the drawing and writes it; the others write nothing (and
  /// succeed). Write() updates the stages before it, which are collective: call it on
  /// every process. Default: the global controller
  /// (vtkMultiProcessController::GetGlobalController()); SetController(nullptr) makes
  /// each process of an MPI program write its own drawing.
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkLineDrawingWriter();
  ~vtkLineDrawingWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  bool Reached = false; // WriteData ran in this Write()

  char* FileName = nullptr;
  vtkIllustrationView* View = nullptr;
  vtkIllustrationView* PageView = nullptr; // of the strokes' page, when View is not set
  double BackgroundColor[3] = { 1.0, 1.0, 1.0 };
  bool TransparentBackground = false;
  bool Labels = false;
  std::set<std::string> LabelObjects;
  std::map<std::string, std::string> LabelTexts;
  std::set<std::string> UnmatchedLabelsWarned; // names warned of, once each
  double LabelFontSize = 12.0;
  std::string LabelFont = "sans-serif";
  int LabelSide = LABELS_AUTO;
  int NumberOfLabels = 0;
  double LabelColor[3] = { -1.0, 0.0, 0.0 };         // [0] < 0: from the background
  std::map<int, std::array<double, 2>> LabelAnchors; // by ObjectId, from the last write
  std::string LastError;
  vtkIdType NumberOfVisibleStrokes = 0;
  vtkIdType NumberOfHiddenStrokes = 0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkLineDrawingWriter(const vtkLineDrawingWriter&) = delete;
  void operator=(const vtkLineDrawingWriter&) = delete;
  void Fail(const std::string& reason, unsigned long code);
  // View, or without one the page of `input`'s field arrays (null when it has none).
  vtkIllustrationView* DrawingView(vtkPolyData* input);
};

#endif
