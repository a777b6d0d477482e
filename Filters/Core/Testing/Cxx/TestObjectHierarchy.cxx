// SPDX-License-Identifier: BSD-3-Clause
// The object hierarchy: parents, sub-trees, group nodes, and cycles refused.
#include "IllustrationTestUtilities.h"

#include "vtkIllustrationObjectHierarchy.h"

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
  return test::Result("TestObjectHierarchy");
}
