// SPDX-License-Identifier: BSD-3-Clause
// Scene set-up for the `illustrate` program: reading mesh files into objects,
// validating them, and making the view camera (named views or a cam.json file).
#ifndef IllustrateScene_h
#define IllustrateScene_h

#include "vtkCommand.h"

#include <string>

class vtkCamera;
class vtkMultiBlockDataSet;

namespace illustrate
{
// Keeps the first error or warning message an algorithm reports.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (this->Message.empty() && data)
    {
      std::string text = static_cast<const char*>(data);
      // Keep the last line of VTK's multi-line message, trimmed.
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      const size_t nl = text.find_last_of('\n');
      if (nl != std::string::npos)
      {
        text = text.substr(nl + 1);
      }
      this->Message = text;
    }
    (void)event;
  }
  std::string Message;
};

/// Read one mesh file (PLY, STL, OBJ, VTP, glTF/GLB, by extension) and append its
/// objects to `scene` as named blocks. A glTF scene gives one object per mesh.
/// Returns false with a one-line reason (without the file name) in `error`.
bool ReadMesh(const std::string& path, vtkMultiBlockDataSet* scene, long& triangles, std::string& error);

/// Replace every object made of several connected parts (sharing no point position) by
/// one object per part, named "NAME/part N" in the order of their first polygon.
void SplitParts(vtkMultiBlockDataSet* scene);

/// Names accepted by MakeNamedView.
const char* NamedViews();

/// Frame every point of the scene from a named view (front, back, left, right, top,
/// bottom, iso) so that it fills the image with a 5% margin; +Y is up, front looks along -Z.
bool MakeNamedView(const std::string& view, vtkMultiBlockDataSet* scene, double aspect,
  bool parallel, vtkCamera* camera, std::string& error);

/// Read a cam.json file: {"position":[x,y,z], "focal_point":[x,y,z], "view_up":[x,y,z],
/// "view_angle":30, "parallel":false, "parallel_scale":1}.
bool ReadCameraJson(const std::string& path, vtkCamera* camera, std::string& error);

/// Set near and far planes so that the bounds lie between them.
void ResetClippingRange(vtkCamera* camera, const double bounds[6]);
}

#endif
