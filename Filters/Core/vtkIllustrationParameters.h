// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationParameters.h
 * @brief  Tables of the numeric parameters of the illustration classes: their names in
 *         scene documents, their valid ranges, and how to get and set them.
 *
 * A class that has parameters a scene document stores, an animation keys or a user
 * interface edits describes them once in a ParameterTable: each Parameter has the key
 * used in scene documents and animation paths (segments separated by '.' name nested
 * objects, e.g. "light.position"), its kind (a number, a flag, one of named choices,
 * or a vector of numbers; numbers may be whole numbers only), its valid range and any further rule,
 * and functions that read and write it on an object. The class's own checks (CheckParameters()),
 * vtkIllustrationSceneReader and vtkIllustrationSceneWriter all use the same table, so each
 * validation rule lives in one place. Values are doubles (choices by index, flags as 0/1). Not
 * wrapped: C++ only.
 */
#ifndef vtkIllustrationParameters_h
#define vtkIllustrationParameters_h

#include "vtkObject.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace vtkIllustration
{
struct Parameter
{
  enum Kinds
  {
    NUMBER,
    BOOLEAN,
    CHOICE,
    VECTOR
  };
  using Getter = std::function<void(vtkObject* target, const std::string& node, double* value)>;
  using Setter =
    std::function<void(vtkObject* target, const std::string& node, const double* value)>;
  using Rule = std::function<std::string(const double* value)>;
  using Presence = std::function<bool(vtkObject* target, const std::string& node)>;

  std::string Key;
  int Kind = NUMBER;
  int Size = 1; // components of a VECTOR
  double Min = -HUGE_VAL, Max = HUGE_VAL;
  bool ExclusiveMin = false, ExclusiveMax = false;
  std::vector<std::string> Choices; // CHOICE: names of the values 0, 1, ...
  bool Integral = false;            // whole numbers only
  bool Required = false;            // a scene document must give it
  bool Animatable = true;           // keyframe tracks may drive it
  Rule Extra;                       // a further rule; an empty string when valid
  Getter Get;
  Setter Set;
  Presence IsSet; // a writer stores it only when true (none: always)

  /// An empty string when `value` (Size components) is valid, otherwise the reason
  /// ("must be greater than 0").
  std::string Check(const double* value) const
  {
    for (int i = 0; i < this->Size; ++i)
    {
      const double v = value[i];
      if (!std::isfinite(v))
      {
        return "must be finite";
      }
      if (this->Integral && v != std::floor(v))
      {
        return "must be a whole number";
      }
      if (this->Kind == CHOICE &&
        (v < 0 || v >= static_cast<double>(this->Choices.size()) || v != std::floor(v)))
      {
        return "must be one of " + this->ChoiceList();
      }
      const bool low = this->ExclusiveMin ? !(v > this->Min) : !(v >= this->Min);
      const bool high = this->ExclusiveMax ? !(v < this->Max) : !(v <= this->Max);
      if (low || high)
      {
        return "out of range (" + this->RangeText() + ")";
      }
    }
    return this->Extra ? this->Extra(value) : std::string();
  }

  /// "must be at least 0 and at most 1", "must be greater than 0", ...
  std::string RangeText() const
  {
    std::string text;
    if (this->Min > -HUGE_VAL)
    {
      text =
        (this->ExclusiveMin ? "must be greater than " : "must be at least ") + Format(this->Min);
    }
    if (this->Max < HUGE_VAL)
    {
      text += (text.empty() ? "must be " : " and ") +
        std::string(this->ExclusiveMax ? "less than " : "at most ") + Format(this->Max);
    }
    return text.empty() ? "must be finite" : text;
  }

  /// The choices, comma separated.
  std::string ChoiceList() const
  {
    std::string all;
    for (size_t i = 0; i < this->Choices.size(); ++i)
    {
      all += (i ? ", " : "") + this->Choices[i];
    }
    return all;
  }

  /// The index of a choice's name, -1 for none.
  int ChoiceIndex(const std::string& name) const
  {
    for (size_t i = 0; i < this->Choices.size(); ++i)
    {
      if (this->Choices[i] == name)
      {
        return static_cast<int>(i);
      }
    }
    return -1;
  }

  static std::string Format(double v)
  {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.10g", v);
    return buf;
  }

  // ---- Builders.
  static Parameter Number(
    const std::string& key, Getter get, Setter set, double min = -HUGE_VAL, double max = HUGE_VAL)
  {
    Parameter p;
    p.Key = key;
    p.Get = std::move(get);
    p.Set = std::move(set);
    p.Min = min;
    p.Max = max;
    return p;
  }
  static Parameter Vector(const std::string& key, int size, Getter get, Setter set)
  {
    Parameter p = Number(key, std::move(get), std::move(set));
    p.Kind = VECTOR;
    p.Size = size;
    return p;
  }
  static Parameter Boolean(const std::string& key, Getter get, Setter set)
  {
    Parameter p = Number(key, std::move(get), std::move(set), 0, 1);
    p.Kind = BOOLEAN;
    p.Animatable = false;
    return p;
  }
  static Parameter Choice(
    const std::string& key, std::vector<std::string> choices, Getter get, Setter set)
  {
    Parameter p = Number(key, std::move(get), std::move(set));
    p.Kind = CHOICE;
    p.Choices = std::move(choices);
    p.Animatable = false;
    return p;
  }
  Parameter& Greater(double min)
  {
    this->Min = min;
    this->ExclusiveMin = true;
    return *this;
  }
  Parameter& AtLeast(double min)
  {
    this->Min = min;
    this->ExclusiveMin = false;
    return *this;
  }
  Parameter& AtMost(double max)
  {
    this->Max = max;
    this->ExclusiveMax = false;
    return *this;
  }
  Parameter& Less(double max)
  {
    this->Max = max;
    this->ExclusiveMax = true;
    return *this;
  }
  Parameter& Whole()
  {
    this->Integral = true;
    return *this;
  }
  Parameter& MustGive()
  {
    this->Required = true;
    return *this;
  }
  Parameter& Also(Rule rule)
  {
    this->Extra = std::move(rule);
    return *this;
  }
  Parameter& StoredWhen(Presence presence)
  {
    this->IsSet = std::move(presence);
    return *this;
  }
  Parameter& Static()
  {
    this->Animatable = false;
    return *this;
  }
};

using ParameterTable = std::vector<Parameter>;

/// The parameter of `table` with `key`, or nullptr.
inline const Parameter* FindParameter(const ParameterTable& table, const std::string& key)
{
  for (const Parameter& p : table)
  {
    if (p.Key == key)
    {
      return &p;
    }
  }
  return nullptr;
}

/// The first invalid parameter of `target` as "key: reason", or an empty string.
inline std::string CheckParameters(
  const ParameterTable& table, vtkObject* target, const std::string& node = std::string())
{
  std::vector<double> v;
  for (const Parameter& p : table)
  {
    v.assign(static_cast<size_t>(p.Size), 0.0);
    p.Get(target, node, v.data());
    const std::string why = p.Check(v.data());
    if (!why.empty())
    {
      return p.Key + ": " + why;
    }
  }
  return std::string();
}

/// Rules shared by several tables.
inline std::string NonZeroVector(const double* v, int n)
{
  for (int i = 0; i < n; ++i)
  {
    if (v[i] != 0.0)
    {
      return std::string();
    }
  }
  return "must not be zero";
}
}

/// A number parameter read and written by the Get/Set methods of `Class` named `Name`.
#define vtkIllustrationNumberParameter(Class, key, Name)                                           \
  vtkIllustration::Parameter::Number(                                                              \
    key,                                                                                           \
    [](vtkObject* o, const std::string&, double* v) { *v = static_cast<Class*>(o)->Get##Name(); }, \
    [](vtkObject* o, const std::string&, const double* v)                                          \
    { static_cast<Class*>(o)->Set##Name(*v); })

/// A vector parameter of `n` components read and written by Get/Set`Name`.
#define vtkIllustrationVectorParameter(Class, key, n, Name)                                        \
  vtkIllustration::Parameter::Vector(                                                              \
    key, n,                                                                                        \
    [](vtkObject* o, const std::string&, double* v)                                                \
    {                                                                                              \
      const double* x = static_cast<Class*>(o)->Get##Name();                                       \
      for (int i = 0; i < n; ++i)                                                                  \
      {                                                                                            \
        v[i] = x[i];                                                                               \
      }                                                                                            \
    },                                                                                             \
    [](vtkObject* o, const std::string&, const double* v)                                          \
    { static_cast<Class*>(o)->Set##Name(v); })

/// A flag read and written by Get/Set`Name` (bool or int).
#define vtkIllustrationBooleanParameter(Class, key, Name)                                          \
  vtkIllustration::Parameter::Boolean(                                                             \
    key,                                                                                           \
    [](vtkObject* o, const std::string&, double* v)                                                \
    { *v = static_cast<Class*>(o)->Get##Name() ? 1.0 : 0.0; },                                     \
    [](vtkObject* o, const std::string&, const double* v)                                          \
    { static_cast<Class*>(o)->Set##Name(*v != 0.0); })

/// One of named choices, stored by Get/Set`Name` as an int.
#define vtkIllustrationChoiceParameter(Class, key, Name, ...)                                      \
  vtkIllustration::Parameter::Choice(                                                              \
    key, { __VA_ARGS__ },                                                                          \
    [](vtkObject* o, const std::string&, double* v) { *v = static_cast<Class*>(o)->Get##Name(); }, \
    [](vtkObject* o, const std::string&, const double* v)                                          \
    { static_cast<Class*>(o)->Set##Name(static_cast<int>(*v)); })

#endif
