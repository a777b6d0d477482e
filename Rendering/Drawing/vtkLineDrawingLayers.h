// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkLineDrawingLayers.h
 * @brief  Private to vtkLineDrawingWriter: strokes grouped into the layers of a drawing,
 *         and the back ends that draw them.
 *
 * BuildLayers() reads the image-space strokes of vtkLineStyleFilter into one layer per
 * (object, visibility) pair, each holding pieces of constant colour; DrawLayers() walks
 * them in order through a Canvas. The SVG back end (vtkLineDrawingSVG.cxx) and the Cairo
 * back end for PDF, EPS and raster images (vtkLineDrawingCairo.cxx) implement Canvas.
 * Not installed.
 */
#ifndef vtkLineDrawingLayers_h
#define vtkLineDrawingLayers_h

#include "vtkType.h"

#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace vtkLineDrawing
{
struct P2
{
  double X, Y;
};

struct RGBA
{
  double R, G, B, A;
  bool operator==(const RGBA& o) const { return R == o.R && G == o.G && B == o.B && A == o.A; }
  bool operator!=(const RGBA& o) const { return !(*this == o); }
};

/// A constant-colour piece of a stroke; when its Widths vary it is drawn as an outline.
struct Piece
{
  std::vector<P2> Points;
  std::vector<double> Widths;
  RGBA Color;
  bool Varying;
  bool Butt = false;             // flat ends instead of round ones
  double Dash[2] = { 0.0, 0.0 }; // dash and gap, output units; 0: solid
  double DashOffset = 0.0;       // where in the pattern the piece starts (clipped strokes)
};

struct Layer
{
  int Object;
  int Class; // vtkIllustration::VisibilityClasses: hidden, visible, visible through context
  std::vector<Piece> Pieces;
  vtkIdType Strokes = 0;
};

/// Layers keyed by (object, drawing order): within an object hidden lines first, then
/// those seen through a context object, then the plainly visible ones.
using Layers = std::map<std::pair<int, int>, Layer>;

/// The names of the strokes' objects (their ObjectNames field array), by ObjectId; empty
/// without one.
std::vector<std::string> ObjectNames(vtkPolyData* strokes);

/// The strokes of `input` (image coordinates; point arrays Width, Color, Saturation,
/// Opacity, cell arrays Visible, ObjectId, LineEnd, Dash, each used when present).
/// Coordinates are image pixels of a `width` x `height` image: strokes are cut at
/// non-finite points and clipped to a frame of one image size around the image (what
/// lies further out cannot show, and would only cost time), keeping their dash phase;
/// widths are at most four image sizes, dashes and gaps at least half a pixel.
Layers BuildLayers(vtkPolyData* input, int width, int height);

/// The outline of a variable-width polyline: one quad per segment joining the two end
/// discs tangentially, plus a disc at every point, all wound the same way so that a
/// non-zero fill gives their union.
struct Outline
{
  std::vector<std::array<P2, 4>> Quads;
  std::vector<std::pair<P2, double>> Discs;
};
Outline MakeOutline(const Piece& piece);

/// A drawing back end.
class Canvas
{
public:
  virtual ~Canvas() = default;
  virtual void BeginGroup(const std::string& id, const std::string& label) = 0;
  virtual void EndGroup() = 0;
  /// A polyline of constant width; dash[0] > 0 makes it dashed.
  /// dashOffset: where in the dash pattern the polyline starts.
  virtual void StrokePolyline(const std::vector<P2>& pts, double width, const RGBA& c,
    const double dash[2], double dashOffset, bool butt) = 0;
  virtual void FillOutline(const Outline& o, const RGBA& c) = 0;
  /// A solid polyline whose width varies (a piece with Varying set): by default the
  /// filled union of its outline (MakeOutline), which a back end that draws triangles
  /// may draw otherwise.
  virtual void FillVaryingPiece(const Piece& piece)
  {
    this->FillOutline(MakeOutline(piece), piece.Color);
  }
  /// Text with its baseline's left end at `at`, `size` output units high.
  virtual void Text(
    const P2& at, const std::string& text, const std::string& font, double size, const RGBA& c) = 0;
};

/// What the label layer shows (vtkLineDrawingLabels.cxx).
struct LabelOptions
{
  enum Sides
  {
    AUTO = 0,
    LEFT = 1,
    RIGHT = 2
  };
  bool Enabled = false;
  std::set<std::string> Objects;            // by name; empty: every object
  std::map<std::string, std::string> Texts; // by name; otherwise LabelText(name)
  double FontSize = 12.0;
  std::string Font = "sans-serif";
  int Side = AUTO;
  double Color[3] = { 0.0, 0.0, 0.0 };
};

/// A placed label: its text's baseline starts at Position; its leader runs from Attach
/// (beside the text) to Anchor (a visible stroke point of its object).
struct Label
{
  int Object = -1;
  std::string Text;
  P2 Anchor{ 0, 0 }, Position{ 0, 0 }, Attach{ 0, 0 };
  bool Left = true;
  double Width = 0, Size = 0;
};

/// `text` with every byte that is not part of a valid UTF-8 sequence, and every control
/// character, replaced by '?' (names from files may be in any encoding; XML and Cairo
/// take only UTF-8).
std::string PrintableUtf8(const std::string& text);

/// "11_left_caudate_nucleus" -> "left caudate nucleus": an object name as a label.
std::string LabelText(const std::string& objectName);
/// The labels of the chosen objects that have visible strokes, placed in columns beside
/// the drawing: anchors on visible strokes, no two labels overlapping, no two leaders
/// crossing.
/// `previous`: the anchors of the last frame, by object; an object whose visible strokes
/// pass within two font sizes of its previous anchor keeps the point nearest it, so
/// anchors follow their objects from frame to frame.
std::vector<Label> PlaceLabels(vtkPolyData* strokes, const std::vector<std::string>& names,
  const LabelOptions& options, int width, int height, const std::map<int, P2>& previous);
/// The label layer (a group named "labels"): leaders, anchor dots, texts.
void DrawLabels(Canvas& canvas, const std::vector<Label>& labels, const LabelOptions& options);

/// A text as Canvas::Text draws it.
struct TextItem
{
  P2 At; // its baseline's left end
  std::string Text, Font;
  double Size;
  RGBA Color;
};
/// Texts as the Cairo back end draws them on a `width` x `height` page, for a window:
/// each in a tile of whole page pixels (x and y of its top left corner, y down, width,
/// height; clipped to the page, empty for a text that shows nowhere), and all the tiles
/// in one `image` (RGBA, straight alpha, rows top to bottom, `imageSize` pixels), tile i
/// with its top left corner at places[i], in columns at most 4096 pixels high (a texture
/// any OpenGL takes): a tile's pixels drawn at its rectangle show the text where the
/// page has it. Returns false with `error` when Cairo fails.
bool RasterizeTexts(const std::vector<TextItem>& texts, int width, int height,
  std::vector<std::array<int, 4>>& tiles, std::vector<std::array<int, 2>>& places, int imageSize[2],
  std::vector<unsigned char>& image, std::string& error);

/// Draw every layer in order, one group per object holding one group per visibility
/// class, in output pixels (a page back end scales pixels to its own unit, so a width
/// has one physical size, width / DPI inches, in every format). Returns the strokes
/// drawn, visible and hidden.
void DrawLayers(Canvas& canvas, Layers& layers, const std::vector<std::string>& objectNames,
  vtkIdType& visibleStrokes, vtkIdType& hiddenStrokes);

/// Back ends: write `layers` to `path` (a temporary name; the caller renames it).
/// Return false with a reason.
bool WriteSVG(const std::string& path, Layers& layers, const std::vector<std::string>& names,
  const std::vector<Label>& labels, const LabelOptions& labelOptions, int width, int height,
  double dpi, const double background[3], bool transparent, vtkIdType& visibleStrokes,
  vtkIdType& hiddenStrokes, std::string& error);
/// Frames (image files of one size) assembled into an animated image (GIF) at `fps`.
bool WriteAnimation(
  const std::string& path, const std::vector<std::string>& frames, double fps, std::string& error);

/// Frames (PNG files of one size) encoded by Debian's `ffmpeg` (found on PATH) as H.264
/// MP4, or VP9 WebM when `webm`, at `fps`.
bool WriteVideo(const std::string& path, const std::vector<std::string>& frames, double fps,
  bool webm, std::string& error);
/// Whether `ffmpeg` runs and has the encoder WriteVideo needs; otherwise false, with why.
bool CanWriteVideo(bool webm, std::string& error);

/// 8-bit pixels (rows top to bottom; RGB, or RGBA with straight alpha) encoded as PNG
/// or as deflate-compressed TIFF, with the resolution `dpi` (vtkLineDrawingRaster.cxx).
bool WritePNG(const std::string& path, int width, int height, int channels,
  const unsigned char* pixels, double dpi, std::string& error);
bool WriteTIFF(const std::string& path, int width, int height, int channels,
  const unsigned char* pixels, double dpi, std::string& error);

bool WriteCairo(const std::string& path, int format, Layers& layers,
  const std::vector<std::string>& names, const std::vector<Label>& labels,
  const LabelOptions& labelOptions, int width, int height, double dpi, const double background[3],
  bool transparent, vtkIdType& visibleStrokes, vtkIdType& hiddenStrokes, std::string& error);
}

#endif
