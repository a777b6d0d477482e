// SPDX-License-Identifier: BSD-3-Clause
// The object hierarchy: parents, sub-trees, group nodes, and cycles refused.
#include "IllustrationTestUtilities.h"

#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationObjects.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereSource.h"

#include <array>

namespace
{
// A multiblock of small spheres named as given ("" for no name).
vtkSmartPointer<vtkMultiBlockDataSet> Named(const std::vector<std::string>& names)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (size_t i = 0; i < names.size(); ++i)
  {
    vtkNew<vtkSphereSource> s;
    s->Update();
    const unsigned int b = static_cast<unsigned int>(i);
    mb->SetBlock(b, s->GetOutput());
    if (!names[i].empty())
    {
      mb->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), names[i].c_str());
    }
  }
  return mb;
}
}

int TestObjectHierarchy(int, char*[])
{
  vtkNew<vtkIllustrationObjectHierarchy> h;
  CHECK(h->SetParent("wheel", "car") == 1);
  CHECK(h->SetParent("body", "car") == 1);
  CHECK(h->SetParent("car", "scene") == 1);
  CHECK(std::string(h->GetParent("wheel")) == "car");
  CHECK(h->GetParent("scene") == nullptr);
  CHECK(h->IsWithin("wheel", "scene"));
  CHECK(h->IsWithin("wheel", "wheel"));
  CHECK(!h->IsWithin("scene", "wheel"));
  CHECK(h->HasNode("car") && h->HasNode("scene") && !h->HasNode("boat"));
  CHECK_EQ(h->GetNumberOfParentLinks(), 3);

  // Direct and indirect cycles are refused and change nothing.
  vtkObject::GlobalWarningDisplayOff();
  const vtkMTimeType before = h->GetMTime();
  CHECK(h->SetParent("scene", "wheel") == 0);
  CHECK(h->SetParent("car", "car") == 0);
  vtkObject::GlobalWarningDisplayOn();
  CHECK(h->GetParent("scene") == nullptr);
  CHECK_EQ(h->GetMTime(), before);

  // An empty parent makes a root.
  CHECK(h->SetParent("wheel", "") == 1);
  CHECK(!h->IsWithin("wheel", "car"));
  // ---- Transforms: invertible relative to their own scale, whatever the units.
  {
    auto diag = [](double a, double b, double c)
    {
      std::array<double, 16> m = { a, 0, 0, 0, 0, b, 0, 0, 0, 0, c, 0, 0, 0, 0, 1 };
      return m;
    };
    CHECK(vtkIllustrationObjectHierarchy::CheckTransform(diag(1e-6, 1e-6, 1e-6).data()).empty());
    CHECK(vtkIllustrationObjectHierarchy::CheckTransform(diag(1e6, 1e6, 1e6).data()).empty());
    CHECK(!vtkIllustrationObjectHierarchy::CheckTransform(diag(1, 1, 0).data()).empty());
    // Two axes almost the same: singular for any practical purpose.
    std::array<double, 16> m = diag(1, 1, 1);
    m[1] = 1.0;
    m[5] = 1e-14;
    CHECK(!vtkIllustrationObjectHierarchy::CheckTransform(m.data()).empty());
    m = diag(1, 1, 1);
    m[12] = 0.5; // projective
    CHECK(!vtkIllustrationObjectHierarchy::CheckTransform(m.data()).empty());
    m = diag(1, 1, 1);
    m[3] = std::nan("");
    CHECK(!vtkIllustrationObjectHierarchy::CheckTransform(m.data()).empty());
  }

  // ---- Object names are unique, across connections too, and never steal a name.
  {
    std::vector<vtkIllustration::SceneObject> objects;
    vtkIllustration::CollectObjects(Named({ "a", "a", "a#2", "", "object 5" }), objects);
    vtkIllustration::CollectObjects(Named({ "a", "b" }), objects);
    const std::vector<std::string> expected = { "a", "a#3", "a#2", "object 3", "object 5", "a#4",
      "b" };
    CHECK_EQ(objects.size(), expected.size());
    for (size_t i = 0; i < objects.size() && i < expected.size(); ++i)
    {
      CHECK_EQ(objects[i].Name, expected[i]);
    }
  }
  return test::Result("TestObjectHierarchy");
}
