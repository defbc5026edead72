// raymarch-compare's settings: one table of keys (the scene file's keys, the command line's
// options without "--"), each with the kind of value it takes and what it sets, and the
// parsing of their values.

#include "CompareCommon.h"

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"

#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace raymarchCompare
{
namespace
{

/// The most samples per pixel --multisamples takes (GL implementations offer 4 to 32).
constexpr int MaxMultiSamples = 32;

//------------------------------------------------------------------------------
// Value parsing: each throws UsageError naming the key.

double Number(const std::string& key, const std::string& value)
{
  double v = 0.0;
  if (!ParseDouble(value, v) || !std::isfinite(v))
  {
    throw UsageError(key + ": '" + value + "' is not a finite number");
  }
  return v;
}

double NumberAtLeast(const std::string& key, const std::string& value, double low, bool strict)
{
  const double v = Number(key, value);
  if (strict ? !(v > low) : !(v >= low))
  {
    std::ostringstream os;
    os << key << ": " << value << " is out of range (must be " << (strict ? "> " : ">= ") << low
       << ")";
    throw UsageError(os.str());
  }
  return v;
}

double NumberIn(const std::string& key, const std::string& value, double low, double high)
{
  const double v = Number(key, value);
  if (v < low || v > high)
  {
    std::ostringstream os;
    os << key << ": " << value << " is out of range (" << low << ".." << high << ")";
    throw UsageError(os.str());
  }
  return v;
}

/** Numbers separated by commas and/or blanks: exactly `count` of them. */
std::vector<double> Numbers(const std::string& key, const std::string& value, size_t count)
{
  std::string text = value;
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  std::vector<double> out;
  std::string word;
  while (in >> word)
  {
    double v = 0.0;
    if (!ParseDouble(word, v) || !std::isfinite(v))
    {
      throw UsageError(key + ": '" + word + "' in '" + value + "' is not a finite number");
    }
    out.push_back(v);
  }
  if (out.size() != count)
  {
    throw UsageError(key + ": '" + value + "' must be " + std::to_string(count) +
      " numbers (separated by commas or blanks), not " + std::to_string(out.size()));
  }
  return out;
}

/** "G0 A0 G1 A1 ...": at least one pair, G increasing (>= 0), A in [0, 1]. */
std::vector<double> GradientOpacityPairs(const std::string& key, const std::string& value)
{
  std::string text = value;
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  size_t count = 0;
  for (std::string word; in >> word;)
  {
    ++count;
  }
  if (count == 0 || count % 2 != 0)
  {
    throw UsageError(key + ": '" + value + "' must be pairs 'G0 A0 G1 A1 ...' (G: gradient " +
      "magnitude, A: opacity factor 0..1)");
  }
  const std::vector<double> pairs = Numbers(key, value, count);
  for (size_t i = 0; i < pairs.size(); i += 2)
  {
    if (pairs[i] < 0.0 || (i > 0 && !(pairs[i] > pairs[i - 2])) || pairs[i + 1] < 0.0 ||
      pairs[i + 1] > 1.0)
    {
      throw UsageError(key + ": '" + value +
        "': each G must be >= 0 and larger than the one before, each A in 0..1");
    }
  }
  return pairs;
}

/** A cropping preset's name (vtkVolumeMapper's VTK_CROP_*) or 0xHEX, any of the 27 bits. */
int CroppingFlags(const std::string& key, const std::string& value)
{
  static const std::map<std::string, int> presets = { { "subvolume", VTK_CROP_SUBVOLUME },
    { "fence", VTK_CROP_FENCE },
    { "inverted-fence", VTK_CROP_INVERTED_FENCE },
    { "cross", VTK_CROP_CROSS },
    { "inverted-cross", VTK_CROP_INVERTED_CROSS } };
  const auto preset = presets.find(Lower(value));
  if (preset != presets.end())
  {
    return preset->second;
  }
  const std::string hex = Lower(value);
  char* end = nullptr;
  const long long flags =
    hex.rfind("0x", 0) == 0 && hex.size() > 2 ? std::strtoll(hex.c_str() + 2, &end, 16) : -1;
  if (!end || *end != '\0' || flags < 0 || flags > 0x7ffffff)
  {
    throw UsageError(key + ": '" + value +
      "' must be subvolume, fence, inverted-fence, cross, inverted-cross or 0xHEX (27 bits, " +
      "bit i + 3 j + 9 k keeps region (i, j, k))");
  }
  return static_cast<int>(flags);
}

bool Boolean(const std::string& key, const std::string& value)
{
  const std::string v = Lower(value);
  if (v == "on" || v == "yes" || v == "true" || v == "1")
  {
    return true;
  }
  if (v == "off" || v == "no" || v == "false" || v == "0")
  {
    return false;
  }
  throw UsageError(key + ": '" + value + "' is not on or off");
}

int Side(const std::string& key, const std::string& text, const std::string& whole, int lo, int hi)
{
  return ParseSide(key, Trim(text), whole, lo, hi, "N or WxH");
}

/** "N" or "AxB" (or "AxBxC" when `parts` is 3): fills `out` with `parts` sides. */
void Sizes(const std::string& key, const std::string& value, int parts, int lo, int hi, int* out)
{
  std::vector<std::string> pieces;
  std::string piece;
  for (char c : value)
  {
    if (c == 'x' || c == 'X')
    {
      pieces.push_back(piece);
      piece.clear();
    }
    else
    {
      piece += c;
    }
  }
  pieces.push_back(piece);
  if (pieces.size() == 1)
  {
    const int n = Side(key, pieces[0], value, lo, hi);
    std::fill(out, out + parts, n);
    return;
  }
  if (static_cast<int>(pieces.size()) != parts)
  {
    throw UsageError(key + ": '" + value + "' must be N or " + (parts == 2 ? "WxH" : "NXxNYxNZ"));
  }
  for (int i = 0; i < parts; ++i)
  {
    out[i] = Side(key, pieces[i], value, lo, hi);
  }
}

//------------------------------------------------------------------------------
// The table.

using Setter = void (*)(Options& o, const std::string& key, const std::string& value);

struct Key
{
  KeyKind Kind;
  Setter Set;
};

using KeyTable = std::map<std::string, Key>;

void AddSceneKeys(KeyTable& t)
{
  t["name"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.Name = v; } };
  t["description"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.Description = v; } };
  t["note"] = { KeyKind::Value, [](Options& o, const std::string&, const std::string& v) {
                 o.Note = o.Note.empty() ? v : o.Note + " " + v;
               } };
  t["define"] = { KeyKind::Repeatable,
    [](Options& o, const std::string&, const std::string& v)
    {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
      {
        throw UsageError("define: '" + v + "' must be NAME=VALUE");
      }
      o.Defines[v.substr(0, eq)] = v.substr(eq + 1);
    } };
}

void AddVolumeKeys(KeyTable& t)
{
  t["volume"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.Volume = v; } };
  t["skip-if-missing"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v)
    { o.SkipIfMissing = Boolean(k, v); } };
  t["phantom-size"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                         Sizes(k, v, 3, 2, 512, o.PhantomSize);
                       } };
  t["phantom-type"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) {
      o.PhantomType = CheckChoice(k, v, { "uchar", "short", "ushort", "int", "float", "double" });
    } };
  t["spacing"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      const auto s = Numbers(k, v, 3);
      for (int i = 0; i < 3; ++i)
      {
        if (!(s[i] > 0.0))
        {
          throw UsageError("spacing: '" + v + "' must be three numbers > 0");
        }
        o.Spacing[i] = s[i];
      }
      o.SpacingGiven = true;
    } };
  t["mask"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                 o.Mask = CheckChoice(k, v, { "none", "sphere", "labels" });
               } };
  t["mask-type"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                      o.MaskType = CheckChoice(k, v, { "binary", "label-map" });
                    } };
  t["mask-blend-factor"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.MaskBlendFactor = NumberIn(k, v, 0.0, 1.0); } };
  t["label-functions"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) {
      o.LabelFunctions = CheckChoice(k, v, { "none", "colours", "gradient" });
    } };
  t["scalars"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                    o.Scalars = CheckChoice(k, v, { "points", "cells" });
                  } };
  t["components"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                       o.Components = static_cast<int>(NumberIn(k, v, 1, 4));
                     } };
  t["independent-components"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v)
    { o.IndependentComponents = Boolean(k, v); } };
  t["component-weights"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      const auto w = Numbers(k, v, 4);
      for (int i = 0; i < 4; ++i)
      {
        o.ComponentWeights[i] = w[i];
      }
    } };
}

void AddClassificationKeys(KeyTable& t)
{
  t["transfer-function"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.TransferFunction = CheckChoice(k,
        v,
        { "phantom",
          "phantom-iso",
          "ct-bone-skin",
          "grayscale-ramp",
          "tissue",
          "faint",
          "ct-fat-lung" });
    } };
  t["interpolation"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) {
      o.Interpolation = CheckChoice(k, v, { "nearest", "linear" });
    } };
  t["scalar-opacity-unit-distance"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.ScalarOpacityUnitDistance = NumberAtLeast(k, v, 0.0, true); } };
  t["shade"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v) { o.Shade = Boolean(k, v); } };
  t["ambient"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                    o.Ambient = NumberAtLeast(k, v, 0.0, false);
                  } };
  t["diffuse"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                    o.Diffuse = NumberAtLeast(k, v, 0.0, false);
                  } };
  t["specular"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                     o.Specular = NumberAtLeast(k, v, 0.0, false);
                   } };
  t["specular-power"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.SpecularPower = NumberIn(k, v, 0.0, 128.0); } };
  t["blend"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.Blend = CheckChoice(
        k, v, { "composite", "isosurface", "maximum", "minimum", "average", "additive" });
    } };
  t["average-range"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      const auto r = Numbers(k, v, 2);
      if (!(r[0] <= r[1]))
      {
        throw UsageError(k + ": '" + v + "' must be LO HI with LO <= HI (scalar units)");
      }
      std::copy(r.begin(), r.end(), o.AverageRange);
      o.AverageRangeGiven = true;
    } };
  t["transfer-function-2d"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) {
      o.TransferFunction2D = CheckChoice(k, v, { "none", "ramp" });
    } };
  t["gradient-opacity"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.GradientOpacity = GradientOpacityPairs(k, v); } };
  const Setter iso = [](Options& o, const std::string& k, const std::string& v) {
    o.IsoValues.push_back({ Number(k, v), k == "iso-normalized" });
  };
  t["iso"] = { KeyKind::Repeatable, iso };
  t["iso-normalized"] = { KeyKind::Repeatable, iso };
}

void AddClippingKeys(KeyTable& t)
{
  const Setter clip = [](Options& o, const std::string& k, const std::string& v)
  {
    if (v == "none")
    {
      o.Planes.clear();
      return;
    }
    const auto n = Numbers(k, v, 6);
    Plane p{ { n[0], n[1], n[2] }, { n[3], n[4], n[5] }, k == "clip-relative" };
    if (vtkMath::Norm(p.Normal) == 0.0)
    {
      throw UsageError(k + ": '" + v + "' has a zero normal");
    }
    if (o.Planes.size() >= 8)
    {
      throw UsageError(k + ": at most 8 clipping planes");
    }
    o.Planes.push_back(p);
  };
  t["clip"] = { KeyKind::Repeatable, clip };
  t["clip-relative"] = { KeyKind::Repeatable, clip };
  t["cropping"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v) { o.Cropping = Boolean(k, v); } };
  t["cropping-planes"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      const auto f = Numbers(k, v, 6);
      for (int a = 0; a < 3; ++a)
      {
        if (!(f[2 * a] <= f[2 * a + 1]))
        {
          throw UsageError(k + ": '" + v + "' must be 'X0 X1 Y0 Y1 Z0 Z1' with each low <= " +
            "its high (fractions of the bounds)");
        }
      }
      std::copy(f.begin(), f.end(), o.CroppingPlanes);
      o.CroppingDetailsGiven = true;
    } };
  t["cropping-flags"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.CroppingFlags = CroppingFlags(k, v);
      o.CroppingDetailsGiven = true;
    } };
  t["vtk-compatible"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.VTKCompatible = Boolean(k, v);
      o.VTKCompatibleGiven = true;
    } };
}

void AddOursOnlyKeys(KeyTable& t)
{
  t["classification"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) {
      o.Classification = CheckChoice(k, v, { "transfer-function", "lookup-table", "grayscale" });
    } };
  t["compositing"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                        o.Compositing = CheckChoice(k, v, { "corrected", "first-order" });
                      } };
  t["clip-mode"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                      o.ClipMode = CheckChoice(k, v, { "all", "wedge" });
                    } };
  t["iso-model"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                      o.IsoModel = CheckChoice(k, v, { "vtk", "lab" });
                    } };
  t["gradient-step"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.GradientStepInVoxels = NumberIn(k, v, 1e-6, 1000.0); } };
}

/** Three numbers into @p point. */
void SetPoint(const std::string& key, const std::string& value, double point[3])
{
  const auto v = Numbers(key, value, 3);
  std::copy(v.begin(), v.end(), point);
}

void AddCameraKeys(KeyTable& t)
{
  t["camera"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      std::vector<std::string> names = CameraPresetNames();
      names.insert(names.begin(), "reset");
      o.Camera = CheckChoice(k, v, names);
    } };
  t["azimuth"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) { o.Azimuth = Number(k, v); } };
  t["elevation"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) { o.Elevation = Number(k, v); } };
  t["roll"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v) { o.Roll = Number(k, v); } };
  t["view-angle"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.ViewAngle = NumberIn(k, v, 1e-3, 179.0);
      o.ViewAngleGiven = true;
    } };
  t["parallel"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v) { o.Parallel = Boolean(k, v); } };
  t["zoom"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                 o.Zoom = NumberAtLeast(k, v, 0.0, true);
               } };
  const Setter position = [](Options& o, const std::string& k, const std::string& v)
  {
    SetPoint(k, v, o.Position);
    o.HavePosition = true;
    o.PositionRelative = k == "position-relative";
  };
  t["position"] = { KeyKind::Value, position };
  t["position-relative"] = { KeyKind::Value, position };
  const Setter focal = [](Options& o, const std::string& k, const std::string& v)
  {
    SetPoint(k, v, o.FocalPoint);
    o.HaveFocalPoint = true;
    o.FocalPointRelative = k == "focal-point-relative";
  };
  t["focal-point"] = { KeyKind::Value, focal };
  t["focal-point-relative"] = { KeyKind::Value, focal };
  t["view-up"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      SetPoint(k, v, o.ViewUp);
      if (vtkMath::Norm(o.ViewUp) == 0.0)
      {
        throw UsageError("view-up: '" + v + "' is a zero vector");
      }
      o.HaveViewUp = true;
    } };
  t["clipping-range"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      const auto r = Numbers(k, v, 2);
      if (!(r[0] > 0.0) || !(r[1] > r[0]))
      {
        throw UsageError("clipping-range: '" + v + "' must be NEAR,FAR with 0 < NEAR < FAR");
      }
      o.ClippingRange[0] = r[0];
      o.ClippingRange[1] = r[1];
      o.HaveClippingRange = true;
    } };
}

void AddSurroundingKeys(KeyTable& t)
{
  t["lights"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                   o.Lights = CheckChoice(k, v, { "headlight", "positional", "none" });
                 } };
  t["actor"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.Actor = CheckChoice(k, v, { "none", "outline", "plane", "translucent" });
      o.ActorGiven = true;
    } };
  t["multisamples"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      long long n = 0;
      if (!ParseInt(v, n) || n < 0 || n > MaxMultiSamples)
      {
        throw UsageError(k + ": '" + v + "' must be a whole number 0.." +
          std::to_string(MaxMultiSamples) + " (0: no multisampling)");
      }
      o.MultiSamples = static_cast<int>(n);
      o.MultiSamplesGiven = true;
    } };
  t["depth-peeling"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v)
    { o.DepthPeeling = Boolean(k, v); } };
  t["defaults"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v) { o.Defaults = Boolean(k, v); } };
}

void AddImageKeys(KeyTable& t)
{
  t["sample-distance"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    { o.SampleDistance = NumberAtLeast(k, v, 0.0, true); } };
  t["sample-distance-voxels"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      o.SampleDistanceInVoxels = NumberAtLeast(k, v, 0.0, true);
      o.SampleDistance = 0.0;
    } };
  t["jitter"] = { KeyKind::Boolean,
    [](Options& o, const std::string& k, const std::string& v) { o.Jitter = Boolean(k, v); } };
  t["size"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      int wh[2];
      Sizes(k, v, 2, MinImageSize, MaxImageSize, wh);
      o.Width = wh[0];
      o.Height = wh[1];
    } };
  t["heat-scale"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                       o.HeatScale = static_cast<int>(NumberIn(k, v, 1, 255));
                     } };
}

void AddOutputKeys(KeyTable& t)
{
  t["output-prefix"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.OutputPrefix = v; } };
  t["json"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.Json = v; } };
  t["write-images"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                         o.WriteImages = CheckChoice(k, v, { "always", "on-failure", "never" });
                       } };
  // "none" takes a threshold back (the matrix's unasserted runs of an asserted scene file).
  t["min-psnr"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                     o.MinPSNR = v == "none" ? std::nan("") : Number(k, v);
                   } };
  t["min-within2"] = { KeyKind::Value,
    [](Options& o, const std::string& k, const std::string& v)
    {
      if (v == "none")
      {
        o.MinWithin2 = std::nan("");
        return;
      }
      const double w = Number(k, v);
      if (w < 0.0 || w > 1.0)
      {
        throw UsageError(
          "min-within2: " + v + " is out of range (a fraction 0..1, e.g. 0.995 for 99.5%)");
      }
      o.MinWithin2 = w;
    } };
  t["expect-error"] = { KeyKind::Value,
    [](Options& o, const std::string&, const std::string& v) { o.ExpectError = v; } };
  t["min-coverage"] = { KeyKind::Value, [](Options& o, const std::string& k, const std::string& v) {
                         o.MinCoverage = NumberIn(k, v, 0.0, 1.0);
                       } };
}

const KeyTable& Keys()
{
  static const KeyTable keys = []
  {
    KeyTable t;
    AddSceneKeys(t);
    AddVolumeKeys(t);
    AddClassificationKeys(t);
    AddClippingKeys(t);
    AddOursOnlyKeys(t);
    AddCameraKeys(t);
    AddSurroundingKeys(t);
    AddImageKeys(t);
    AddOutputKeys(t);
    return t;
  }();
  return keys;
}

} // namespace

bool FindKey(const std::string& key, KeyKind& kind)
{
  const auto it = Keys().find(key);
  if (it == Keys().end())
  {
    return false;
  }
  kind = it->second.Kind;
  return true;
}

void ApplySetting(Options& o, const std::string& key, const std::string& value)
{
  if (value.empty())
  {
    throw UsageError(key + " needs a non-empty value");
  }
  const auto it = Keys().find(key);
  if (it == Keys().end())
  {
    throw UsageError("unknown setting '" + key + "'");
  }
  it->second.Set(o, key, value);
}

} // namespace raymarchCompare
