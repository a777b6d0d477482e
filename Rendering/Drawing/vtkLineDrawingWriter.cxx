// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineDrawingWriter.h"

#include "vtkIllustrationSetters.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFiles.h"
#include "vtkIllustrationMessages.h"
#include "vtkIllustrationView.h"
#include "vtkLineDrawingLayers.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkIllustrationPieces.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkLineDrawingWriter);
vtkCxxSetObjectMacro(vtkLineDrawingWriter, Controller, vtkMultiProcessController);
vtkCxxSetObjectMacro(vtkLineDrawingWriter, View, vtkIllustrationView);

//------------------------------------------------------------------------------
vtkLineDrawingWriter::vtkLineDrawingWriter()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkLineDrawingWriter::~vtkLineDrawingWriter()
{
  this->SetController(nullptr);
  this->SetFileName(nullptr);
  this->SetView(nullptr);
  if (this->PageView)
  {
    this->PageView->Delete();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkLineDrawingWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineDrawingWriter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->View)
  {
    t = std::max(t, this->View->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::GetFormatFromFileName(const char* fileName)
{
  if (!fileName)
  {
    return UNKNOWN_FORMAT;
  }
  std::string name = fileName;
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  const size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || name.find('/', dot) != std::string::npos)
  {
    return UNKNOWN_FORMAT;
  }
  const std::string ext = name.substr(dot + 1);
  if (ext == "svg")
  {
    return SVG;
  }
  if (ext == "pdf")
  {
    return PDF;
  }
  if (ext == "eps")
  {
    return EPS;
  }
  if (ext == "png")
  {
    return PNG;
  }
  if (ext == "tif" || ext == "tiff")
  {
    return TIFF;
  }
  return UNKNOWN_FORMAT;
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::Fail(const std::string& reason, unsigned long code)
{
  this->LastError = reason;
  this->SetErrorCode(code);
  vtkErrorMacro(<< reason);
}

//------------------------------------------------------------------------------
namespace
{
// The kind of animated output `path` names: 'g' GIF, 'm' MP4, 'w' WebM, 0 none.
char AnimatedKind(const std::string& path)
{
  auto endsWith = [&](const char* ext)
  {
    const size_t n = std::strlen(ext);
    return path.size() > n && path.compare(path.size() - n, n, ext) == 0;
  };
  return endsWith(".gif") ? 'g' : endsWith(".mp4") ? 'm' : endsWith(".webm") ? 'w' : 0;
}
const char* const NotAnimated = "animated output is a .gif, .mp4 or .webm file";

// Whether labels on `rgb` are written white (a light or transparent one takes black).
bool DarkBackground(const double rgb[3], bool transparent)
{
  return !transparent && 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2] < 0.5;
}
}

//------------------------------------------------------------------------------
std::string vtkLineDrawingWriter::CanWriteAnimatedImage(const std::string& path)
{
  const char kind = AnimatedKind(path);
  if (!kind)
  {
    return NotAnimated;
  }
  const bool gif = kind == 'g', webm = kind == 'w';
  std::string error;
  if (!gif && !vtkLineDrawing::CanWriteVideo(webm, error))
  {
    return error;
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkLineDrawingWriter::WriteAnimatedImage(
  const std::string& path, const std::vector<std::string>& frames, double fps)
{
  const char kind = AnimatedKind(path);
  if (!kind)
  {
    return NotAnimated;
  }
  const bool gif = kind == 'g', webm = kind == 'w';
  if (frames.empty() || !(fps > 0) || !std::isfinite(fps))
  {
    return "no frames, or a frame rate that is not positive";
  }
  const std::string temp = vtkIllustration::TemporaryFileName(path);
  std::string error;
  const bool ok = gif ? vtkLineDrawing::WriteAnimation(temp, frames, fps, error)
                      : vtkLineDrawing::WriteVideo(temp, frames, fps, webm, error);
  if (!ok || std::rename(temp.c_str(), path.c_str()) != 0)
  {
    std::remove(temp.c_str());
    return error.empty() ? std::string("cannot write the file") : error;
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::SetBackgroundColor(double r, double g, double b)
{
  const double rgb[3] = { r, g, b };
  vtkIllustration::SetFinite(this, "BackgroundColor", this->BackgroundColor, rgb, 3);
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::Write()
{
  this->Reached = false;
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const int result = this->Superclass::Write();
  if (!this->Reached && this->LastError.empty() && this->GetInputAlgorithm())
  {
    this->Fail(std::string(this->FileName ? this->FileName : "") +
        ": nothing was written: a stage upstream failed (its error says why).",
      vtkErrorCode::UnknownError);
    return 0;
  }
  return result && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

//------------------------------------------------------------------------------
std::vector<vtkLineDrawing::Label> vtkLineDrawingWriter::PlaceLabels(vtkPolyData* strokes,
  const std::vector<std::string>& names, const int size[2],
  std::map<int, std::array<double, 2>>& anchors, vtkLineDrawing::LabelOptions& options,
  const double* background)
{
  options.Enabled = this->Labels;
  options.Objects = this->LabelObjects;
  options.Texts = this->LabelTexts;
  options.FontSize = this->LabelFontSize;
  options.Font = this->LabelFont;
  options.Side = this->LabelSide;
  if (background && !this->GetLabelColorIsSet())
  {
    std::fill(options.Color, options.Color + 3, DarkBackground(background, false) ? 1.0 : 0.0);
  }
  else
  {
    this->GetLabelColor(options.Color);
  }
  if (!this->Labels)
  {
    return {};
  }
  // Objects to label, or label texts, for names the drawing has no object of: said once.
  {
    const std::set<std::string> known(names.begin(), names.end());
    std::set<std::string> asked = this->LabelObjects;
    for (const auto& kv : this->LabelTexts)
    {
      asked.insert(kv.first);
    }
    std::vector<std::string> unmatched;
    for (const std::string& name : asked)
    {
      if (!known.count(name) && this->UnmatchedLabelsWarned.insert(name).second)
      {
        unmatched.push_back(name);
      }
    }
    if (!unmatched.empty())
    {
      vtkWarningMacro(<< "Labels asked for " << vtkIllustration::QuotedNames(unmatched)
                      << ": the drawing has no object of "
                      << (unmatched.size() > 1 ? "these names" : "that name") << ".");
    }
  }
  std::map<int, vtkLineDrawing::P2> previous;
  for (const auto& kv : anchors)
  {
    previous[kv.first] = { kv.second[0], kv.second[1] };
  }
  std::vector<vtkLineDrawing::Label> labels =
    vtkLineDrawing::PlaceLabels(strokes, names, options, size[0], size[1], previous);
  anchors.clear();
  for (const auto& l : labels)
  {
    anchors[l.Object] = { l.Anchor.X, l.Anchor.Y };
  }
  return labels;
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::UpdateLabelHistory()
{
  this->LastError.clear();
  if (!this->Labels)
  {
    return 0;
  }
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->LastError = "no input";
    return -1;
  }
  vtkAlgorithmOutput* port = this->GetInputConnection(0, 0);
  if (!port->GetProducer()->Update(port->GetIndex(), nullptr) || !this->GetInput())
  {
    this->LastError = "the strokes could not be computed";
    return -1;
  }
  vtkPolyData* input = this->GetInput();
  vtkIllustrationView* view = this->DrawingView(input);
  const std::string why = view ? view->Validate() : std::string("no view (SetView)");
  if (!why.empty())
  {
    this->LastError = why;
    return -1;
  }
  vtkLineDrawing::LabelOptions options;
  return static_cast<int>(this
                            ->PlaceLabels(input, vtkLineDrawing::ObjectNames(input),
                              view->GetImageSize(), this->LabelAnchors, options)
                            .size());
}

//------------------------------------------------------------------------------
vtkIllustrationView* vtkLineDrawingWriter::DrawingView(vtkPolyData* input)
{
  if (this->View || !input)
  {
    return this->View;
  }
  vtkDataArray* size = input->GetFieldData()->GetArray(vtkIllustration::ImageSizeArray);
  vtkDataArray* dpi = input->GetFieldData()->GetArray(vtkIllustration::DPIArray);
  if (!size || size->GetNumberOfComponents() != 2 || size->GetNumberOfTuples() < 1 || !dpi ||
    dpi->GetNumberOfTuples() < 1)
  {
    return nullptr;
  }
  if (!this->PageView)
  {
    this->PageView = vtkIllustrationView::New();
  }
  const double w = size->GetComponent(0, 0), h = size->GetComponent(0, 1);
  const double d = dpi->GetComponent(0, 0);
  // Out-of-range values are left for Validate() to refuse, as a view of its own would be.
  auto pixels = [](double v)
  { return std::isfinite(v) && v >= 0 && v < 1e9 ? static_cast<int>(v) : 0; };
  this->PageView->SetImageSize(pixels(w), pixels(h));
  if (std::isfinite(d))
  {
    this->PageView->SetDPI(d);
  }
  return this->PageView;
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::WriteData()
{
  this->Reached = true;
  this->LastError.clear();
  this->NumberOfVisibleStrokes = this->NumberOfHiddenStrokes = 0;
  vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller);
  if (distributed && distributed->GetLocalProcessId() != 0)
  {
    return; // process 0 holds the drawing
  }
  vtkPolyData* input = this->GetInput();
  const std::string fileName = this->FileName ? this->FileName : "";
  if (fileName.empty())
  {
    this->Fail("No file name was given.", vtkErrorCode::NoFileNameError);
    return;
  }
  const int format = GetFormatFromFileName(fileName.c_str());
  if (format == UNKNOWN_FORMAT)
  {
    this->Fail(fileName + ": unknown extension (use .svg, .pdf, .eps, .png, .tif or .tiff).",
      vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  vtkIllustrationView* view = input ? this->DrawingView(input) : this->View;
  const std::string why = view ? view->Validate() : std::string("no view (SetView)");
  if (!why.empty())
  {
    this->Fail(fileName + ": " + why + ".", vtkErrorCode::UserError);
    return;
  }
  vtkDataArray* imageSpace = input->GetFieldData()->GetArray(vtkIllustration::ImageSpaceArray);
  if (input->GetNumberOfLines() > 0 &&
    !(imageSpace && imageSpace->GetNumberOfTuples() > 0 && imageSpace->GetComponent(0, 0) != 0))
  {
    this->Fail(fileName +
        ": the lines are not strokes in image space (draw them with vtkLineStyleFilter first).",
      vtkErrorCode::UserError);
    return;
  }

  const int* imageSize = view->GetImageSize();
  vtkLineDrawing::Layers layers = vtkLineDrawing::BuildLayers(input, imageSize[0], imageSize[1]);
  const std::vector<std::string> names = vtkLineDrawing::ObjectNames(input);
  const int* size = view->GetImageSize();
  const double dpi = view->GetDPI();
  vtkLineDrawing::LabelOptions labelOptions;
  const std::vector<vtkLineDrawing::Label> labels =
    this->PlaceLabels(input, names, size, this->LabelAnchors, labelOptions);
  this->NumberOfLabels = static_cast<int>(labels.size());
  const std::string temp = vtkIllustration::TemporaryFileName(fileName);
  std::string failure;
  const bool ok = format == SVG
    ? vtkLineDrawing::WriteSVG(temp, layers, names, labels, labelOptions, size[0], size[1], dpi,
        this->BackgroundColor, this->TransparentBackground, this->NumberOfVisibleStrokes,
        this->NumberOfHiddenStrokes, failure)
    : vtkLineDrawing::WriteCairo(temp, format, layers, names, labels, labelOptions, size[0],
        size[1], dpi, this->BackgroundColor, this->TransparentBackground,
        this->NumberOfVisibleStrokes, this->NumberOfHiddenStrokes, failure);
  const int writeErrno = errno;
  if (!ok || std::rename(temp.c_str(), fileName.c_str()) != 0)
  {
    if (ok)
    {
      failure = std::strerror(errno);
    }
    else
    {
      // The back ends' messages name the temporary file: name the user's; a full disk
      // is said as such.
      for (size_t at = failure.find(temp); at != std::string::npos; at = failure.find(temp))
      {
        failure.replace(at, temp.size(), fileName);
      }
      if ((writeErrno == ENOSPC || writeErrno == EDQUOT || writeErrno == EFBIG) &&
        failure.find(std::strerror(writeErrno)) == std::string::npos)
      {
        failure += std::string(": ") + std::strerror(writeErrno);
      }
    }
    std::remove(temp.c_str());
    this->NumberOfVisibleStrokes = this->NumberOfHiddenStrokes = 0;
    this->Fail(fileName + ": cannot write (" + failure + ").", vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::AddLabelObject(const char* name)
{
  if (name && this->LabelObjects.insert(name).second)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::RemoveAllLabelObjects()
{
  if (!this->LabelObjects.empty())
  {
    this->LabelObjects.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::SetObjectLabelText(const char* object, const char* text)
{
  const std::string key = object ? object : "";
  if (!text || !*text)
  {
    if (this->LabelTexts.erase(key))
    {
      this->Modified();
    }
    return;
  }
  auto& t = this->LabelTexts[key];
  if (t != text)
  {
    t = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::SetLabelColor(double r, double g, double b)
{
  const double rgb[3] = { r, g, b };
  if (!(std::isfinite(r) && std::isfinite(g) && std::isfinite(b)))
  {
    vtkErrorMacro(<< "LabelColor must be finite.");
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    this->LabelColor[k] = std::min(1.0, std::max(0.0, rgb[k]));
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::GetLabelColor(double rgb[3]) const
{
  if (this->LabelColor[0] >= 0)
  {
    std::copy(this->LabelColor, this->LabelColor + 3, rgb);
    return;
  }
  // Black on a light background, white on a dark one.
  std::fill(
    rgb, rgb + 3, DarkBackground(this->BackgroundColor, this->TransparentBackground) ? 1.0 : 0.0);
}

//------------------------------------------------------------------------------
const char* vtkLineDrawingWriter::GetLabelObject(int i) const
{
  if (i < 0 || i >= static_cast<int>(this->LabelObjects.size()))
  {
    return nullptr;
  }
  return std::next(this->LabelObjects.begin(), i)->c_str();
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::RemoveAllObjectLabelTexts()
{
  if (!this->LabelTexts.empty())
  {
    this->LabelTexts.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkLineDrawingWriter::GetObjectLabelTextObject(int i) const
{
  if (i < 0 || i >= static_cast<int>(this->LabelTexts.size()))
  {
    return nullptr;
  }
  return std::next(this->LabelTexts.begin(), i)->first.c_str();
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::GetLabelParameters(vtkIllustration::ParameterTable& table)
{
  table.push_back(vtkIllustrationChoiceParameter(
    vtkLineDrawingWriter, "side", LabelSide, "auto", "left", "right"));
  table.push_back(vtkIllustrationNumberParameter(vtkLineDrawingWriter, "size", LabelFontSize)
                    .AtLeast(1)
                    .AtMost(1000)
                    .Static());
  table.push_back(vtkIllustration::Parameter::Vector(
    "color", 3,
    [](vtkObject* o, const std::string&, double* v)
    { static_cast<vtkLineDrawingWriter*>(o)->GetLabelColor(v); },
    [](vtkObject* o, const std::string&, const double* v)
    { static_cast<vtkLineDrawingWriter*>(o)->SetLabelColor(v[0], v[1], v[2]); })
                    .AtLeast(0)
                    .AtMost(1)
                    .Static()
                    .StoredWhen([](vtkObject* o, const std::string&)
                      { return static_cast<vtkLineDrawingWriter*>(o)->GetLabelColorIsSet(); }));
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::SetLabelFont(const char* family)
{
  const std::string f = family && *family ? family : "sans-serif";
  if (f != this->LabelFont)
  {
    this->LabelFont = f;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "BackgroundColor: " << this->BackgroundColor[0] << " " << this->BackgroundColor[1]
     << " " << this->BackgroundColor[2] << "\n";
  os << indent << "TransparentBackground: " << this->TransparentBackground << "\n";
  os << indent << "Labels: " << this->Labels << " (" << this->LabelObjects.size()
     << " label objects, " << this->LabelTexts.size() << " texts)\n";
  os << indent << "LabelFontSize: " << this->LabelFontSize << " LabelFont: " << this->LabelFont
     << " LabelSide: " << this->LabelSide << " NumberOfLabels: " << this->NumberOfLabels << "\n";
  os << indent << "NumberOfVisibleStrokes: " << this->NumberOfVisibleStrokes << "\n";
  os << indent << "NumberOfHiddenStrokes: " << this->NumberOfHiddenStrokes << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
