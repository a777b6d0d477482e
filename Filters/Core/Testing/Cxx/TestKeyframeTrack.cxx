// SPDX-License-Identifier: BSD-3-Clause
// Keyframe tracks: keys are hit exactly; step and linear; Kochanek-Bartels with all
// parameters 0 is Catmull-Rom, equals vtkKochanekSpline for any tension, continuity and
// bias on unevenly spaced keys, and tension 1 gives zero tangents; continuity and bias
// change the tangents as the formulas say; Hermite segments as glTF defines them;
// rotations stay unit quaternions, slerp at constant speed.
#include "IllustrationTestUtilities.h"

#include "vtkKeyframeTrack.h"
#include "vtkKochanekSpline.h"
#include "vtkMath.h"

#include <array>

int TestKeyframeTrack(int, char*[])
{
  const double times[] = { 0.0, 1.0, 2.5, 3.0, 5.0 };
  const double values[] = { 0.0, 2.0, -1.0, 0.5, 3.0 };

  // ---- Keys are hit exactly, in any mode; before and after, the end values.
  for (int mode = vtkKeyframeTrack::STEP; mode <= vtkKeyframeTrack::HERMITE; ++mode)
  {
    vtkNew<vtkKeyframeTrack> t;
    for (int i = 4; i >= 0; --i) // out of order: kept sorted
    {
      CHECK_EQ(t->AddKey(times[i], values[i], mode), 0);
    }
    for (int i = 0; i < 5; ++i)
    {
      CHECK_EQ(t->GetKeyTime(i), times[i]);
      CHECK_EQ(t->Evaluate(times[i]), values[i]);
    }
    CHECK_EQ(t->Evaluate(-3.0), values[0]);
    CHECK_EQ(t->Evaluate(9.0), values[4]);
  }

  // ---- Step and linear.
  {
    vtkNew<vtkKeyframeTrack> t;
    t->AddKey(0, 1.0, vtkKeyframeTrack::STEP);
    t->AddKey(2, 5.0, vtkKeyframeTrack::LINEAR);
    t->AddKey(4, 3.0);
    CHECK_EQ(t->Evaluate(1.999), 1.0);
    CHECK_NEAR(t->Evaluate(3.0), 4.0, 1e-15);
    CHECK_EQ(t->AddKey(2, 7.0, vtkKeyframeTrack::LINEAR), 1); // same time: replaced
    CHECK_EQ(t->GetNumberOfKeys(), 3);
    CHECK_NEAR(t->Evaluate(3.0), 5.0, 1e-15);
    const double nan = std::nan("");
    CHECK_EQ(t->AddKey(nan, 1.0), -1);
    CHECK_EQ(t->AddKey(1.0, nan), -1);
    CHECK_EQ(t->GetNumberOfKeys(), 3);
  }

  // ---- TCB 0/0/0 on evenly spaced keys is Catmull-Rom.
  {
    vtkNew<vtkKeyframeTrack> t;
    const double p[4] = { 1.0, 3.0, 2.0, 6.0 };
    for (int i = 0; i < 4; ++i)
    {
      t->AddKey(i, p[i]);
    }
    for (double u = 0; u <= 1.0; u += 0.125)
    {
      const double cr = 0.5 *
        (2 * p[1] + (-p[0] + p[2]) * u + (2 * p[0] - 5 * p[1] + 4 * p[2] - p[3]) * u * u +
          (-p[0] + 3 * p[1] - 3 * p[2] + p[3]) * u * u * u);
      CHECK_NEAR(t->Evaluate(1.0 + u), cr, 1e-12);
    }
  }

  // ---- Equal to vtkKochanekSpline (the same end tangents given to it) for any
  // tension, continuity and bias, on unevenly spaced keys.
  const double tcbs[][3] = { { 0, 0, 0 }, { 0.5, 0, 0 }, { 0, 0.7, 0 }, { 0, 0, -0.6 },
    { -0.3, 0.4, 0.8 }, { 1, 0, 0 } };
  for (const auto& tcb : tcbs)
  {
    vtkNew<vtkKeyframeTrack> t;
    vtkNew<vtkKochanekSpline> k;
    for (int i = 0; i < 5; ++i)
    {
      t->SetKeyTCB(t->AddKey(times[i], values[i]), tcb[0], tcb[1], tcb[2]);
      k->AddPoint(times[i], values[i]);
    }
    k->SetDefaultTension(tcb[0]);
    k->SetDefaultContinuity(tcb[1]);
    k->SetDefaultBias(tcb[2]);
    // Our end tangents: the missing neighbour is the key itself.
    const double T = tcb[0], C = tcb[1], B = tcb[2];
    k->SetLeftConstraint(1);
    k->SetLeftValue((values[1] - values[0]) * (1 - T) * (1 - C) * (1 - B) / 2);
    k->SetRightConstraint(1);
    k->SetRightValue((values[4] - values[3]) * (1 - T) * (1 - C) * (1 + B) / 2);
    double worst = 0;
    for (double x = 0; x <= 5.0; x += 0.01)
    {
      worst = std::max(worst, std::fabs(t->Evaluate(x) - k->Evaluate(x)));
    }
    CHECK(worst < 1e-9);
    if (!(worst < 1e-9))
    {
      std::cerr << "TCB " << T << " " << C << " " << B << ": differs from vtkKochanekSpline by "
                << worst << std::endl;
    }
  }

  // ---- Tension 1: zero tangents at every key (an ease in and out).
  {
    vtkNew<vtkKeyframeTrack> t;
    for (int i = 0; i < 5; ++i)
    {
      t->SetKeyTCB(t->AddKey(times[i], values[i]), 1, 0, 0);
    }
    for (int i = 0; i < 5; ++i)
    {
      const double h = 1e-5;
      if (i > 0)
      {
        CHECK_NEAR((values[i] - t->Evaluate(times[i] - h)) / h, 0.0, 1e-3);
      }
      if (i < 4)
      {
        CHECK_NEAR((t->Evaluate(times[i] + h) - values[i]) / h, 0.0, 1e-3);
      }
    }
  }

  // ---- Continuity and bias as the formulas say, at the middle key of 0, 1, 3 at times
  // 0, 1, 2 (chords 1 before, 2 after; even spacing). Slopes per unit time.
  {
    auto slopes = [](double c, double b, double& in, double& out)
    {
      vtkNew<vtkKeyframeTrack> t;
      const double v[3] = { 0, 1, 3 };
      for (int i = 0; i < 3; ++i)
      {
        t->SetKeyTCB(t->AddKey(i, v[i]), 0, c, b);
      }
      const double h = 1e-6;
      in = (t->Evaluate(1.0) - t->Evaluate(1.0 - h)) / h;
      out = (t->Evaluate(1.0 + h) - t->Evaluate(1.0)) / h;
    };
    double in, out;
    slopes(0, 0, in, out);
    CHECK_NEAR(in, 1.5, 1e-4); // the mean chord: smooth
    CHECK_NEAR(out, 1.5, 1e-4);
    slopes(-1, 0, in, out); // continuity -1: each side its own chord, a corner
    CHECK_NEAR(in, 1.0, 1e-4);
    CHECK_NEAR(out, 2.0, 1e-4);
    slopes(1, 0, in, out); // continuity 1: each side the other's chord
    CHECK_NEAR(in, 2.0, 1e-4);
    CHECK_NEAR(out, 1.0, 1e-4);
    slopes(0, 1, in, out); // bias 1: the chord before only
    CHECK_NEAR(in, 1.0, 1e-4);
    CHECK_NEAR(out, 1.0, 1e-4);
    slopes(0, -1, in, out); // bias -1: the chord after only
    CHECK_NEAR(in, 2.0, 1e-4);
    CHECK_NEAR(out, 2.0, 1e-4);
  }

  // ---- Hermite (glTF CUBICSPLINE): p = h00 v0 + h10 dt b0 + h01 v1 + h11 dt a1.
  {
    vtkNew<vtkKeyframeTrack> t;
    t->SetNumberOfComponents(2);
    const double v0[2] = { 1, 0 }, v1[2] = { 3, 2 };
    const double a1[2] = { -1, 4 }, b0[2] = { 2, -3 }, zero[2] = { 0, 0 };
    t->SetKeyTangents(t->AddKey(1.0, v0, vtkKeyframeTrack::HERMITE), zero, b0);
    t->SetKeyTangents(t->AddKey(3.0, v1, vtkKeyframeTrack::HERMITE), a1, zero);
    const double dt = 2.0;
    for (double s = 0; s <= 1.0; s += 0.25)
    {
      double out[2];
      t->Evaluate(1.0 + s * dt, out);
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
      const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      for (int c = 0; c < 2; ++c)
      {
        CHECK_NEAR(out[c], h00 * v0[c] + h10 * dt * b0[c] + h01 * v1[c] + h11 * dt * a1[c], 1e-12);
      }
    }
    vtkNew<vtkKeyframeTrack> empty;
    double none[1] = { 7 };
    CHECK(!empty->Evaluate(0.5, none));
    CHECK_EQ(empty->Evaluate(0.5), 0.0);
  }

  // ---- Rotations: unit quaternions everywhere, keys hit, slerp at constant speed.
  {
    const double s = std::sqrt(0.5);
    const std::array<double, 4> q[4] = { { 0, 0, 0, 1 }, { 0, 0, s, s }, { s, 0, 0, s },
      { 0, -1, 0, 0 } }; // identity, 90 deg about z, 90 deg about x, 180 deg about y
    for (int mode : { vtkKeyframeTrack::LINEAR, vtkKeyframeTrack::TCB, vtkKeyframeTrack::HERMITE })
    {
      vtkNew<vtkKeyframeTrack> t;
      t->SetRotation(true);
      CHECK_EQ(t->GetNumberOfComponents(), 4);
      for (int i = 0; i < 4; ++i)
      {
        std::array<double, 4> scaled = q[i];
        for (double& v : scaled)
        {
          v *= 3.0; // normalized when added
        }
        t->AddKey(i, scaled.data(), mode);
      }
      double worst = 0;
      for (double x = 0; x <= 3.0; x += 0.01)
      {
        double r[4];
        t->Evaluate(x, r);
        worst = std::max(
          worst, std::fabs(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]) - 1));
      }
      CHECK(worst < 1e-12);
      for (int i = 0; i < 4; ++i)
      {
        double r[4];
        t->Evaluate(i, r);
        const double d = r[0] * q[i][0] + r[1] * q[i][1] + r[2] * q[i][2] + r[3] * q[i][3];
        CHECK_NEAR(std::fabs(d), 1.0, 1e-12);
      }
    }
    // Slerp: the angle from the first key grows linearly (45 degrees at the middle).
    vtkNew<vtkKeyframeTrack> t;
    t->SetRotation(true);
    t->AddKey(0, q[0].data(), vtkKeyframeTrack::LINEAR);
    t->AddKey(1, q[1].data(), vtkKeyframeTrack::LINEAR);
    double r[4];
    t->Evaluate(0.5, r);
    CHECK_NEAR(2 * std::acos(r[3]), vtkMath::Pi() / 4, 1e-12);
    // A spherical TCB segment with all keys on one great circle stays on it.
    vtkNew<vtkKeyframeTrack> arc;
    arc->SetRotation(true);
    for (int i = 0; i < 4; ++i)
    {
      const double a = 0.5 * (0.3 + 0.4 * i * i); // about z, unevenly spaced angles
      const double key[4] = { 0, 0, std::sin(a), std::cos(a) };
      arc->AddKey(i, key);
    }
    double worst = 0;
    for (double x = 0; x <= 3.0; x += 0.05)
    {
      arc->Evaluate(x, r);
      worst = std::max(worst, std::fabs(r[0]) + std::fabs(r[1]));
    }
    CHECK(worst < 1e-12);
  }
  return test::Result("TestKeyframeTrack");
}
