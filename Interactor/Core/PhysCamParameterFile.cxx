// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamParameterFile.h"

#include "PhysCamParameterTable.h"

#include <vtk_jsoncpp.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

namespace physcam
{

namespace
{
constexpr const char* FileFormat = "physcam-parameters";
// Version 2 added the body (collisionRadius ... legFrequency); a version 1
// file has none of them and loads with the body off.
constexpr int FileVersion = 2;

Json::Value ToJson(const Vec3& v)
{
  Json::Value a(Json::arrayValue);
  a.append(v.x);
  a.append(v.y);
  a.append(v.z);
  return a;
}

Json::Value ToJson(const bool v[3])
{
  Json::Value a(Json::arrayValue);
  for (int i = 0; i < 3; ++i)
  {
    a.append(v[i]);
  }
  return a;
}

// Reading: each helper returns "" or the reason the field is refused.
std::string ReadNumber(const Json::Value& root, const char* key, double& out)
{
  if (!root.isMember(key))
  {
    return "is missing";
  }
  const Json::Value& v = root[key];
  if (!v.isNumeric() || v.isBool())
  {
    return "is not a number";
  }
  out = v.asDouble();
  if (!std::isfinite(out))
  {
    return "is not finite";
  }
  return {};
}

std::string ReadNumbers(const Json::Value& root, const char* key, int count, double* out)
{
  if (!root.isMember(key))
  {
    return "is missing";
  }
  const Json::Value& v = root[key];
  if (!v.isArray() || static_cast<int>(v.size()) != count)
  {
    return "is not an array of " + std::to_string(count) + " numbers";
  }
  for (int i = 0; i < count; ++i)
  {
    const Json::Value& e = v[static_cast<Json::ArrayIndex>(i)];
    if (!e.isNumeric() || e.isBool() || !std::isfinite(e.asDouble()))
    {
      return "[" + std::to_string(i) + "] is not a finite number";
    }
    out[i] = e.asDouble();
  }
  return {};
}

std::string ReadBools(const Json::Value& root, const char* key, bool out[3])
{
  if (!root.isMember(key))
  {
    return "is missing";
  }
  const Json::Value& v = root[key];
  if (!v.isArray() || v.size() != 3)
  {
    return "is not an array of 3 booleans";
  }
  for (Json::ArrayIndex i = 0; i < 3; ++i)
  {
    if (!v[i].isBool())
    {
      return "[" + std::to_string(i) + "] is not a boolean";
    }
    out[i] = v[i].asBool();
  }
  return {};
}

std::string ReadBool(const Json::Value& root, const char* key, bool& out)
{
  if (!root.isMember(key))
  {
    return "is missing";
  }
  if (!root[key].isBool())
  {
    return "is not a boolean";
  }
  out = root[key].asBool();
  return {};
}

// Whether text is well-formed UTF-8 (JSON text is; a string with stray bytes
// would not be written back as it was read).
bool ValidUtf8(const std::string& text)
{
  std::size_t i = 0;
  while (i < text.size())
  {
    const auto c = static_cast<unsigned char>(text[i]);
    // The bytes that follow a lead byte: 0 (ASCII), 1, 2 or 3; -1 for a byte
    // that cannot start a character.
    const int extra = c < 0x80 ? 0
      : (c >> 5) == 0x6        ? 1
      : (c >> 4) == 0xE        ? 2
      : (c >> 3) == 0x1E       ? 3
                               : -1;
    if (extra < 0 || i + extra >= text.size() + (extra == 0 ? 1 : 0))
    {
      return false;
    }
    unsigned int code = extra == 0 ? c : (c & (0x3F >> extra));
    for (int k = 1; k <= extra; ++k)
    {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next >> 6) != 0x2)
      {
        return false;
      }
      code = (code << 6) | (next & 0x3F);
    }
    // No overlong forms, no surrogates, nothing beyond U+10FFFF.
    const unsigned int least[4] = { 0, 0x80, 0x800, 0x10000 };
    if (code < least[extra] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF)
    {
      return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

// The members that hold one number, with where they go.
struct NumberMember
{
  const char* Key;
  double* Target;
};
} // namespace

bool ValidInputScale(double v)
{
  return std::isfinite(v) && v >= 0.0 && v <= ParameterLimits::MaxThreshold;
}

bool ValidBrakeMultiplier(double v)
{
  return std::isfinite(v) && v >= 1.0 && v <= 1e6;
}

bool ValidCharacteristicLength(double v)
{
  return std::isfinite(v) && v > 0.0 && v <= 1e15;
}

//------------------------------------------------------------------------------
std::string WriteParameterText(const ParameterFileContents& contents)
{
  const Preset& v = contents.Values;
  Json::Value root(Json::objectValue);
  root["format"] = FileFormat;
  root["version"] = FileVersion;
  root["metaphor"] = contents.Metaphor;
  root["characteristicLength"] = contents.CharacteristicLength;
  root["mass"] = v.Model.Mass;
  Json::Value inertia(Json::arrayValue);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      inertia.append(v.Model.Inertia.m[i][j]);
    }
  }
  root["inertiaTensor"] = inertia;
  for (const AxisParameter& q : AxisParameters)
  {
    root[q.Key] = ToJson(v.Model.*q.Member);
  }
  root["translationLock"] = ToJson(v.Model.TranslationLock);
  root["rotationLock"] = ToJson(v.Model.RotationLock);
  root["keepHorizon"] = v.Model.KeepHorizon;
  root["keepHeight"] = v.Model.KeepHeight;
  root["worldUp"] = ToJson(v.Model.WorldUp);
  root["timeStep"] = v.Model.TimeStep;
  for (const BodyParameter& q : BodyParameters)
  {
    root[q.Key] = v.Model.*q.Member;
  }
  root["maximumForce"] = v.MaxForce;
  root["maximumTorque"] = v.MaxTorque;
  root["brakeMultiplier"] = contents.BrakeMultiplier;
  Json::Value fields(Json::arrayValue);
  for (const FieldEntry& f : contents.Fields)
  {
    Json::Value entry(Json::objectValue);
    entry["parameter"] = FieldTargetName(f.Parameter);
    entry["file"] = f.File;
    entry["array"] = f.Array;
    entry["mode"] = f.Absolute ? "absolute" : "multiplier";
    entry["outside"] = f.OutsideDefault ? "default" : "clamp";
    entry["outsideValue"] = f.OutsideValue;
    fields.append(entry);
  }
  root["fields"] = fields;
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "  ";
  builder["precision"] = 17;
  return Json::writeString(builder, root) + "\n";
}

//------------------------------------------------------------------------------
namespace
{
// One field entry of the file, or why it is refused (member relative to the entry).
ParameterFileError ReadFieldEntry(const Json::Value& entry, const std::string& at,
  const std::vector<FieldEntry>& earlier, FieldEntry& out)
{
  if (!entry.isObject())
  {
    return { at, "is not an object" };
  }
  for (const char* key : { "parameter", "file", "array", "mode", "outside" })
  {
    if (!entry.isMember(key) || !entry[key].isString())
    {
      return { at + "." + key, entry.isMember(key) ? "is not a string" : "is missing" };
    }
    if (!ValidUtf8(entry[key].asString()))
    {
      return { at + "." + key, "is not valid UTF-8" };
    }
  }
  int parameter = -1;
  for (int i = 0; i < NumberOfFieldTargets; ++i)
  {
    if (entry["parameter"].asString() == FieldTargetName(static_cast<FieldTarget>(i)))
    {
      parameter = i;
    }
  }
  bool taken = false;
  for (const FieldEntry& e : earlier)
  {
    taken = taken || static_cast<int>(e.Parameter) == parameter;
  }
  if (parameter < 0 || taken)
  {
    return { at + ".parameter",
      "= '" + entry["parameter"].asString() +
        (parameter < 0 ? "' is not a field parameter" : "' has a field already") };
  }
  const std::string mode = entry["mode"].asString();
  const std::string outside = entry["outside"].asString();
  if (mode != "multiplier" && mode != "absolute")
  {
    return { at + ".mode", "= '" + mode + "' is not 'multiplier' or 'absolute'" };
  }
  if (outside != "clamp" && outside != "default")
  {
    return { at + ".outside", "= '" + outside + "' is not 'clamp' or 'default'" };
  }
  double outsideValue = 1.0;
  std::string problem = ReadNumber(entry, "outsideValue", outsideValue);
  if (!problem.empty() || outsideValue < 0.0)
  {
    return { at + ".outsideValue", problem.empty() ? "is negative" : problem };
  }
  out.Parameter = static_cast<FieldTarget>(parameter);
  out.File = entry["file"].asString();
  out.Array = entry["array"].asString();
  out.Absolute = mode == "absolute";
  out.OutsideDefault = outside == "default";
  out.OutsideValue = outsideValue;
  return {};
}

ParameterFileError ReadRoot(const Json::Value& root, ParameterFileContents& out)
{
  if (!root.isMember("format") || !root["format"].isString() ||
    root["format"].asString() != FileFormat)
  {
    return { "format", std::string("is not \"") + FileFormat + "\"" };
  }
  if (!root.isMember("version") || !root["version"].isInt() ||
    (root["version"].asInt() != FileVersion && root["version"].asInt() != 1))
  {
    return { "version", "is not 1 or " + std::to_string(FileVersion) };
  }
  const bool hasBody = root["version"].asInt() >= 2;
  if (!root.isMember("metaphor") || !root["metaphor"].isString())
  {
    return { "metaphor", root.isMember("metaphor") ? "is not a string" : "is missing" };
  }
  ParameterFileContents c;
  c.Metaphor = root["metaphor"].asString();
  if (!ValidUtf8(c.Metaphor))
  {
    return { "metaphor", "is not valid UTF-8" };
  }
  Preset& v = c.Values;
  const NumberMember numbers[] = {
    { "characteristicLength", &c.CharacteristicLength },
    { "mass", &v.Model.Mass },
    { "timeStep", &v.Model.TimeStep },
    { "maximumForce", &v.MaxForce },
    { "maximumTorque", &v.MaxTorque },
    { "brakeMultiplier", &c.BrakeMultiplier },
  };
  std::string problem;
  for (const NumberMember& n : numbers)
  {
    if (!(problem = ReadNumber(root, n.Key, *n.Target)).empty())
    {
      return { n.Key, problem };
    }
  }
  for (const BodyParameter& q : BodyParameters)
  {
    if (!hasBody)
    {
      v.Model.*q.Member = q.Default;
    }
    else if (!(problem = ReadNumber(root, q.Key, v.Model.*q.Member)).empty())
    {
      return { q.Key, problem };
    }
  }
  double values[9];
  if (!(problem = ReadNumbers(root, "inertiaTensor", 9, values)).empty())
  {
    return { "inertiaTensor", problem };
  }
  for (int i = 0; i < 9; ++i)
  {
    v.Model.Inertia.m[i / 3][i % 3] = values[i];
  }
  for (const AxisParameter& q : AxisParameters)
  {
    if (!(problem = ReadNumbers(root, q.Key, 3, values)).empty())
    {
      return { q.Key, problem };
    }
    v.Model.*q.Member = { values[0], values[1], values[2] };
  }
  if (!(problem = ReadNumbers(root, "worldUp", 3, values)).empty())
  {
    return { "worldUp", problem };
  }
  v.Model.WorldUp = { values[0], values[1], values[2] };
  if (!(problem = ReadBools(root, "translationLock", v.Model.TranslationLock)).empty())
  {
    return { "translationLock", problem };
  }
  if (!(problem = ReadBools(root, "rotationLock", v.Model.RotationLock)).empty())
  {
    return { "rotationLock", problem };
  }
  if (!(problem = ReadBool(root, "keepHorizon", v.Model.KeepHorizon)).empty())
  {
    return { "keepHorizon", problem };
  }
  if (!root.isMember("fields") || !root["fields"].isArray())
  {
    return { "fields", root.isMember("fields") ? "is not an array" : "is missing" };
  }
  for (Json::ArrayIndex n = 0; n < root["fields"].size(); ++n)
  {
    FieldEntry entry;
    const ParameterFileError e = ReadFieldEntry(
      root["fields"][n], "fields[" + std::to_string(n) + "]", c.Fields, entry);
    if (!e.Empty())
    {
      return e;
    }
    c.Fields.push_back(entry);
  }
  if (!(problem = ReadBool(root, "keepHeight", v.Model.KeepHeight)).empty())
  {
    return { "keepHeight", problem };
  }

  // Ranges: the same rules as the setters.
  if (!ValidCharacteristicLength(c.CharacteristicLength))
  {
    return { "characteristicLength",
      "= " + FormatExact(c.CharacteristicLength) + " is not in (0, 1e15]" };
  }
  if (!ValidBrakeMultiplier(c.BrakeMultiplier))
  {
    return { "brakeMultiplier", "= " + FormatExact(c.BrakeMultiplier) + " is outside [1, 1e6]" };
  }
  if (!ValidInputScale(v.MaxForce))
  {
    return { "maximumForce", "= " + FormatExact(v.MaxForce) + " is outside [0, 1e30]" };
  }
  if (!ValidInputScale(v.MaxTorque))
  {
    return { "maximumTorque", "= " + FormatExact(v.MaxTorque) + " is outside [0, 1e30]" };
  }
  const std::string invalid = ValidateParameters(v.Model);
  if (!invalid.empty())
  {
    return { invalid.substr(0, invalid.find_first_of(" [=")), "is refused: " + invalid };
  }
  for (const auto& member : root.getMemberNames())
  {
    bool known = member == "format" || member == "version" || member == "metaphor" ||
      member == "inertiaTensor" || member == "worldUp" || member == "translationLock" ||
      member == "rotationLock" || member == "keepHorizon" || member == "keepHeight" ||
      member == "fields";
    for (const NumberMember& n : numbers)
    {
      known = known || member == n.Key;
    }
    for (const AxisParameter& q : AxisParameters)
    {
      known = known || member == q.Key;
    }
    for (const BodyParameter& q : BodyParameters)
    {
      known = known || (hasBody && member == q.Key);
    }
    if (!known)
    {
      return { member, "is not a parameter of this format" };
    }
  }
  v.Model.WorldUp = Normalized(v.Model.WorldUp);
  out = c;
  return {};
}
} // namespace

ParameterFileError ReadParameterText(const std::string& text, ParameterFileContents& out)
{
  try
  {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    {
      return { "", "is empty, not a parameter file" };
    }
    Json::CharReaderBuilder builder;
    builder["collectComments"] = false;
    builder["strictRoot"] = true;
    builder["allowSpecialFloats"] = false;
    builder["rejectDupKeys"] = true;
    builder["failIfExtra"] = true;
    builder["stackLimit"] = MaxParameterFileDepth;
    std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
    Json::Value root;
    std::string parseErrors;
    bool parsed = false;
    try
    {
      parsed = reader->parse(text.data(), text.data() + text.size(), &root, &parseErrors);
    }
    catch (const std::exception&)
    {
      // jsoncpp throws past its stack limit.
      return { "", "is not a parameter file: its JSON nests deeper than " +
          std::to_string(MaxParameterFileDepth) + " levels" };
    }
    if (!parsed)
    {
      return { "", "is not valid JSON: " + parseErrors };
    }
    if (!root.isObject())
    {
      return { "", "does not hold a JSON object" };
    }
    return ReadRoot(root, out);
  }
  catch (const std::exception& e)
  {
    return { "", std::string("cannot be read: ") + e.what() };
  }
}

} // namespace physcam
