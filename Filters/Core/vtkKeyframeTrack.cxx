// SPDX-License-Identifier: BSD-3-Clause
#include "vtkKeyframeTrack.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkKeyframeTrack);

namespace
{
using Quat = std::array<double, 4>; // x, y, z, w

Quat Mul(const Quat& a, const Quat& b)
{
  return { a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] };
}

Quat Conj(const Quat& q)
{
  return { -q[0], -q[1], -q[2], q[3] };
}

double Dot(const Quat& a, const Quat& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

Quat Normalized(Quat q)
{
  const double l = std::sqrt(Dot(q, q));
  for (double& v : q)
  {
    v /= l;
  }
  return q;
}

// log of a unit quaternion: half the rotation angle times the axis.
std::array<double, 3> Log(const Quat& q)
{
  const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  if (s < 1e-300)
  {
    return { 0, 0, 0 };
  }
  const double a = std::atan2(s, q[3]) / s;
  return { q[0] * a, q[1] * a, q[2] * a };
}

Quat Exp(const std::array<double, 3>& v)
{
  const double a = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (a < 1e-300)
  {
    return { v[0], v[1], v[2], 1.0 }; // first order; normalized by the caller's use
  }
  const double s = std::sin(a) / a;
  return { v[0] * s, v[1] * s, v[2] * s, std::cos(a) };
}

// Spherical linear interpolation on the shorter arc.
Quat Slerp(const Quat& a, Quat b, double u)
{
  double d = Dot(a, b);
  if (d < 0)
  {
    for (double& v : b)
    {
      v = -v;
    }
    d = -d;
  }
  if (d > 1.0 - 1e-12)
  {
    Quat q;
    for (int k = 0; k < 4; ++k)
    {
      q[k] = a[k] + u * (b[k] - a[k]);
    }
    return Normalized(q);
  }
  const double theta = std::acos(std::min(1.0, d));
  const double s = std::sin(theta);
  const double wa = std::sin((1 - u) * theta) / s, wb = std::sin(u * theta) / s;
  return { wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2],
    wa * a[3] + wb * b[3] };
}

Quat AsQuat(const std::vector<double>& v)
{
  return { v[0], v[1], v[2], v[3] };
}

// The same hemisphere as `ref`.
Quat Near(const Quat& ref, Quat q)
{
  if (Dot(ref, q) < 0)
  {
    for (double& v : q)
    {
      v = -v;
    }
  }
  return q;
}

// Kochanek-Bartels: from the chords before (cs) and after (cd) a key and the intervals
// before (n0) and after (n1) it, the outgoing tangent (start of the next segment) and
// the incoming one (end of the previous segment), both per segment parameter.
void TCBTangents(double t, double c, double b, const double* cs, const double* cd, int n, double n0,
  double n1, double* out, double* in)
{
  const double outS = (1 - t) * (1 + c) * (1 + b) / 2, outD = (1 - t) * (1 - c) * (1 - b) / 2;
  const double inS = (1 - t) * (1 - c) * (1 + b) / 2, inD = (1 - t) * (1 + c) * (1 - b) / 2;
  const double outScale = 2 * n1 / (n0 + n1), inScale = 2 * n0 / (n0 + n1);
  for (int k = 0; k < n; ++k)
  {
    out[k] = (outS * cs[k] + outD * cd[k]) * outScale;
    in[k] = (inS * cs[k] + inD * cd[k]) * inScale;
  }
}

double H00(double u)
{
  return (2 * u - 3) * u * u + 1;
}
double H10(double u)
{
  return ((u - 2) * u + 1) * u;
}
double H01(double u)
{
  return (3 - 2 * u) * u * u;
}
double H11(double u)
{
  return (u - 1) * u * u;
}
}

//------------------------------------------------------------------------------
vtkKeyframeTrack::vtkKeyframeTrack() = default;

//------------------------------------------------------------------------------
vtkKeyframeTrack::~vtkKeyframeTrack()
{
  this->SetTarget(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkKeyframeTrack::GetInterpolationName(int interpolation)
{
  switch (interpolation)
  {
    case STEP:
      return "step";
    case LINEAR:
      return "linear";
    case TCB:
      return "tcb";
    case HERMITE:
      return "hermite";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkKeyframeTrack::GetInterpolationFromName(const char* name)
{
  for (int i = STEP; i <= HERMITE; ++i)
  {
    if (name && std::strcmp(name, GetInterpolationName(i)) == 0)
    {
      return i;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::SetNumberOfComponents(int n)
{
  n = std::min(64, std::max(1, n));
  if (this->Rotation)
  {
    n = 4;
  }
  if (n != this->NumberOfComponents)
  {
    this->NumberOfComponents = n;
    this->Keys.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::SetRotation(bool rotation)
{
  if (rotation != this->Rotation)
  {
    this->Rotation = rotation;
    this->NumberOfComponents = rotation ? 4 : this->NumberOfComponents;
    this->Keys.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkKeyframeTrack::AddKey(double time, const double* value, int interpolation)
{
  const int n = this->NumberOfComponents;
  if (!value || !std::isfinite(time))
  {
    return -1;
  }
  Key key;
  key.Time = time;
  key.Value.assign(value, value + n);
  for (double v : key.Value)
  {
    if (!std::isfinite(v))
    {
      return -1;
    }
  }
  if (this->Rotation)
  {
    const double l = std::sqrt(Dot(AsQuat(key.Value), AsQuat(key.Value)));
    if (!(l > 0))
    {
      return -1;
    }
    for (double& v : key.Value)
    {
      v /= l;
    }
  }
  key.In.assign(n, 0.0);
  key.Out.assign(n, 0.0);
  key.Interpolation =
    std::min(static_cast<int>(HERMITE), std::max(static_cast<int>(STEP), interpolation));
  auto it = std::lower_bound(
    this->Keys.begin(), this->Keys.end(), time, [](const Key& k, double t) { return k.Time < t; });
  if (it != this->Keys.end() && it->Time == time)
  {
    *it = key;
  }
  else
  {
    it = this->Keys.insert(it, key);
  }
  this->Modified();
  return static_cast<int>(it - this->Keys.begin());
}

//------------------------------------------------------------------------------
int vtkKeyframeTrack::AddKey(double time, double value, int interpolation)
{
  if (this->NumberOfComponents != 1)
  {
    return -1;
  }
  return this->AddKey(time, &value, interpolation);
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::SetKeyInterpolation(int key, int interpolation)
{
  if (key >= 0 && key < this->GetNumberOfKeys() && interpolation >= STEP &&
    interpolation <= HERMITE && this->Keys[key].Interpolation != interpolation)
  {
    this->Keys[key].Interpolation = interpolation;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::SetKeyTCB(int key, double tension, double continuity, double bias)
{
  if (key < 0 || key >= this->GetNumberOfKeys())
  {
    return;
  }
  auto clamp = [](double v) { return std::isfinite(v) ? std::min(1.0, std::max(-1.0, v)) : 0.0; };
  Key& k = this->Keys[key];
  k.Tension = clamp(tension);
  k.Continuity = clamp(continuity);
  k.Bias = clamp(bias);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::SetKeyTangents(int key, const double* in, const double* out)
{
  if (key < 0 || key >= this->GetNumberOfKeys())
  {
    return;
  }
  Key& k = this->Keys[key];
  for (int i = 0; i < this->NumberOfComponents; ++i)
  {
    k.In[i] = in && std::isfinite(in[i]) ? in[i] : 0.0;
    k.Out[i] = out && std::isfinite(out[i]) ? out[i] : 0.0;
  }
  this->Modified();
}

//------------------------------------------------------------------------------
double vtkKeyframeTrack::GetKeyTime(int key) const
{
  return key >= 0 && key < this->GetNumberOfKeys() ? this->Keys[key].Time : 0.0;
}

void vtkKeyframeTrack::GetKeyValue(int key, double* value) const
{
  if (key >= 0 && key < this->GetNumberOfKeys() && value)
  {
    std::copy(this->Keys[key].Value.begin(), this->Keys[key].Value.end(), value);
  }
}

int vtkKeyframeTrack::GetKeyInterpolation(int key) const
{
  return key >= 0 && key < this->GetNumberOfKeys() ? this->Keys[key].Interpolation : -1;
}

void vtkKeyframeTrack::GetKeyTCB(int key, double tcb[3]) const
{
  if (key >= 0 && key < this->GetNumberOfKeys())
  {
    tcb[0] = this->Keys[key].Tension;
    tcb[1] = this->Keys[key].Continuity;
    tcb[2] = this->Keys[key].Bias;
  }
}

void vtkKeyframeTrack::GetKeyTangents(int key, double* in, double* out) const
{
  if (key >= 0 && key < this->GetNumberOfKeys())
  {
    if (in)
    {
      std::copy(this->Keys[key].In.begin(), this->Keys[key].In.end(), in);
    }
    if (out)
    {
      std::copy(this->Keys[key].Out.begin(), this->Keys[key].Out.end(), out);
    }
  }
}

void vtkKeyframeTrack::RemoveAllKeys()
{
  if (!this->Keys.empty())
  {
    this->Keys.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkKeyframeTrack::GetTimeRange(double range[2]) const
{
  if (this->Keys.empty())
  {
    return false;
  }
  range[0] = this->Keys.front().Time;
  range[1] = this->Keys.back().Time;
  return true;
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::Tangents(size_t i, std::vector<double>& out, std::vector<double>& in) const
{
  // Chords before and after key i (a missing neighbour is the key itself), and the
  // intervals (a missing one is the other, so that the spacing adjustment is 1).
  const Key& k = this->Keys[i];
  const size_t last = this->Keys.size() - 1;
  const double n1 = i < last ? this->Keys[i + 1].Time - k.Time : 0.0;
  const double n0 = i > 0 ? k.Time - this->Keys[i - 1].Time : n1;
  const double n1f = i < last ? n1 : n0;
  if (this->Rotation)
  {
    const Quat q = AsQuat(k.Value);
    std::array<double, 3> cs = { 0, 0, 0 }, cd = { 0, 0, 0 };
    if (i > 0)
    {
      cs = Log(Mul(Conj(Near(q, AsQuat(this->Keys[i - 1].Value))), q));
    }
    if (i < last)
    {
      cd = Log(Mul(Conj(q), Near(q, AsQuat(this->Keys[i + 1].Value))));
    }
    out.assign(3, 0.0);
    in.assign(3, 0.0);
    TCBTangents(
      k.Tension, k.Continuity, k.Bias, cs.data(), cd.data(), 3, n0, n1f, out.data(), in.data());
    return;
  }
  const int n = this->NumberOfComponents;
  std::vector<double> cs(n, 0.0), cd(n, 0.0);
  for (int c = 0; c < n; ++c)
  {
    cs[c] = i > 0 ? k.Value[c] - this->Keys[i - 1].Value[c] : 0.0;
    cd[c] = i < last ? this->Keys[i + 1].Value[c] - k.Value[c] : 0.0;
  }
  out.assign(n, 0.0);
  in.assign(n, 0.0);
  TCBTangents(
    k.Tension, k.Continuity, k.Bias, cs.data(), cd.data(), n, n0, n1f, out.data(), in.data());
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::EvaluateRotation(size_t k, double u, double* value) const
{
  const Key& a = this->Keys[k];
  const Key& b = this->Keys[k + 1];
  const Quat qa = AsQuat(a.Value);
  const Quat qb = Near(qa, AsQuat(b.Value));
  Quat q;
  if (a.Interpolation == LINEAR)
  {
    q = Slerp(qa, qb, u);
  }
  else if (a.Interpolation == HERMITE)
  {
    const double dt = b.Time - a.Time;
    for (int c = 0; c < 4; ++c)
    {
      q[c] = H00(u) * qa[c] + H10(u) * dt * a.Out[c] + H01(u) * qb[c] + H11(u) * dt * b.In[c];
    }
    q = Normalized(q);
  }
  else
  {
    // A spherical Bezier segment: control rotations a third of the tangents from the keys.
    std::vector<double> outA, inA, outB, inB;
    this->Tangents(k, outA, inA);
    this->Tangents(k + 1, outB, inB);
    const Quat c1 = Mul(qa, Exp({ outA[0] / 3, outA[1] / 3, outA[2] / 3 }));
    const Quat c2 = Mul(qb, Exp({ -inB[0] / 3, -inB[1] / 3, -inB[2] / 3 }));
    const Quat p01 = Slerp(qa, c1, u), p12 = Slerp(c1, c2, u), p23 = Slerp(c2, qb, u);
    const Quat p012 = Slerp(p01, p12, u), p123 = Slerp(p12, p23, u);
    q = Slerp(p012, p123, u);
  }
  q = Normalized(q);
  std::copy(q.begin(), q.end(), value);
}

//------------------------------------------------------------------------------
bool vtkKeyframeTrack::Evaluate(double time, double* value) const
{
  if (this->Keys.empty() || !value)
  {
    return false;
  }
  const int n = this->NumberOfComponents;
  if (!(time > this->Keys.front().Time) || this->Keys.size() == 1)
  {
    std::copy(this->Keys.front().Value.begin(), this->Keys.front().Value.end(), value);
    return true;
  }
  if (!(time < this->Keys.back().Time))
  {
    std::copy(this->Keys.back().Value.begin(), this->Keys.back().Value.end(), value);
    return true;
  }
  // The segment [k, k + 1] that holds the time.
  const auto it = std::upper_bound(this->Keys.begin(), this->Keys.end(), time,
    [](double t, const Key& key) { return t < key.Time; });
  const size_t k = static_cast<size_t>(it - this->Keys.begin()) - 1;
  const Key& a = this->Keys[k];
  const Key& b = this->Keys[k + 1];
  const double u = (time - a.Time) / (b.Time - a.Time);
  if (a.Interpolation == STEP)
  {
    std::copy(a.Value.begin(), a.Value.end(), value);
    return true;
  }
  if (this->Rotation)
  {
    this->EvaluateRotation(k, u, value);
    return true;
  }
  if (a.Interpolation == LINEAR)
  {
    for (int c = 0; c < n; ++c)
    {
      value[c] = a.Value[c] + u * (b.Value[c] - a.Value[c]);
    }
    return true;
  }
  if (a.Interpolation == HERMITE)
  {
    const double dt = b.Time - a.Time;
    for (int c = 0; c < n; ++c)
    {
      value[c] =
        H00(u) * a.Value[c] + H10(u) * dt * a.Out[c] + H01(u) * b.Value[c] + H11(u) * dt * b.In[c];
    }
    return true;
  }
  std::vector<double> outA, inA, outB, inB;
  this->Tangents(k, outA, inA);
  this->Tangents(k + 1, outB, inB);
  for (int c = 0; c < n; ++c)
  {
    value[c] = H00(u) * a.Value[c] + H10(u) * outA[c] + H01(u) * b.Value[c] + H11(u) * inB[c];
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkKeyframeTrack::Evaluate(double time) const
{
  if (this->NumberOfComponents != 1)
  {
    return 0.0;
  }
  double v = 0.0;
  return this->Evaluate(time, &v) ? v : 0.0;
}

//------------------------------------------------------------------------------
void vtkKeyframeTrack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Target: " << (this->Target ? this->Target : "(none)") << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "Rotation: " << this->Rotation << "\n";
  os << indent << "Keys: " << this->Keys.size() << "\n";
  for (const Key& k : this->Keys)
  {
    os << indent.GetNextIndent() << k.Time << ":";
    for (double v : k.Value)
    {
      os << " " << v;
    }
    os << " (" << GetInterpolationName(k.Interpolation) << ")\n";
  }
}
