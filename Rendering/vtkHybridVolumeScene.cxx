// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeScene.h"
#include "hvOptics.h"
#include "hvVTKArrays.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkHybridVolumeDOIFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <vtk_jsoncpp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeScene);

namespace
{
bool ReadFile(const char* path, std::string& text)
{
  std::ifstream in(path ? path : "", std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

bool ParseJSON(const char* text, Json::Value& root, std::string& errors)
{
  Json::CharReaderBuilder builder;
  builder["rejectDupKeys"] = true;
  std::istringstream in(text ? text : "");
  bool ok = false;
  try
  {
    ok = Json::parseFromStream(builder, in, &root, &errors);
  }
  catch (const std::exception& e)
  {
    // jsoncpp throws instead of reporting where arrays nest past its stack limit.
    errors = e.what();
  }
  // jsoncpp's messages span lines; keep them on one.
  std::replace(errors.begin(), errors.end(), '\n', ' ');
  while (!errors.empty() && errors.back() == ' ')
  {
    errors.pop_back();
  }
  return ok;
}

bool IsNumberVector(const Json::Value& v, unsigned n)
{
  if (!v.isArray() || v.size() != n)
  {
    return false;
  }
  for (const auto& x : v)
  {
    if (!x.isNumeric() || !std::isfinite(x.asDouble()))
    {
      return false;
    }
  }
  return true;
}

bool IsUnitColor(const Json::Value& v)
{
  if (!IsNumberVector(v, 3))
  {
    return false;
  }
  for (const auto& x : v)
  {
    if (x.asDouble() < 0.0 || x.asDouble() > 1.0)
    {
      return false;
    }
  }
  return true;
}
}

vtkHybridVolumeScene::vtkHybridVolumeScene()
  : OpacityMap(vtkPiecewiseFunction::New())
  , ColorMap(vtkColorTransferFunction::New())
  , Camera(vtkCamera::New())
{
  // The default colour map of scene-files.md (cool to warm).
  this->ColorMap->AddRGBPoint(0.0, 0.23, 0.30, 0.75);
  this->ColorMap->AddRGBPoint(0.5, 0.87, 0.87, 0.87);
  this->ColorMap->AddRGBPoint(1.0, 0.71, 0.02, 0.15);
  this->Camera->SetPosition(0, 0, 10);
  this->Camera->SetFocalPoint(0, 0, 0);
  this->Camera->SetViewUp(0, 1, 0);
  this->Camera->SetViewAngle(30.0);
}

vtkHybridVolumeScene::~vtkHybridVolumeScene()
{
  this->OpacityMap->Delete();
  this->ColorMap->Delete();
  this->Camera->Delete();
}

bool vtkHybridVolumeScene::LoadTransferFunction(const char* path)
{
  std::string text;
  if (!ReadFile(path, text))
  {
    vtkErrorMacro("cannot read transfer function file '" << (path ? path : "") << "'");
    return false;
  }
  return this->ParseTransferFunction(text.c_str());
}

bool vtkHybridVolumeScene::ParseTransferFunction(const char* jsonText)
{
  Json::Value root;
  std::string errors;
  if (!ParseJSON(jsonText, root, errors) || !root.isObject())
  {
    vtkErrorMacro("tf.json: not valid JSON (" << errors << ")");
    return false;
  }
  // Validate everything before changing anything, so a bad file leaves the scene as it was.
  std::vector<std::array<double, 4>> colormap;
  for (const auto& key : root.getMemberNames())
  {
    const Json::Value& v = root[key];
    if (key == "colormap")
    {
      if (!v.isArray() || v.empty())
      {
        vtkErrorMacro("tf.json: colormap must be a non-empty list of [x, r, g, b]");
        return false;
      }
      for (const auto& row : v)
      {
        if (!IsNumberVector(row, 4))
        {
          vtkErrorMacro("tf.json: colormap rows must be [x, r, g, b] numbers");
          return false;
        }
        std::array<double, 4> r = { row[0].asDouble(), row[1].asDouble(), row[2].asDouble(),
          row[3].asDouble() };
        if (r[0] < 0.0 || r[0] > 1.0 || (!colormap.empty() && r[0] <= colormap.back()[0]))
        {
          vtkErrorMacro("tf.json: colormap positions must increase within [0, 1]");
          return false;
        }
        for (int c = 1; c < 4; ++c)
        {
          if (r[c] < 0.0 || r[c] > 1.0)
          {
            vtkErrorMacro("tf.json: colormap colours must lie in [0, 1]");
            return false;
          }
        }
        colormap.push_back(r);
      }
    }
    else if (key == "window")
    {
      if (!IsNumberVector(v, 2) || !(v[0].asDouble() < v[1].asDouble()))
      {
        vtkErrorMacro("tf.json: window must be [min, max] with min < max");
        return false;
      }
    }
    else if (key == "optical_model")
    {
      if (!v.isString() || (v.asString() != "emission-absorption" && v.asString() != "iso"))
      {
        vtkErrorMacro("tf.json: optical_model must be \"emission-absorption\" or \"iso\"");
        return false;
      }
    }
    else if (key == "focus_opacity" || key == "context_opacity" || key == "context_luminance")
    {
      if (!v.isNumeric() || v.asDouble() < 0.0 || v.asDouble() > 1.0)
      {
        vtkErrorMacro("tf.json: " << key << " must be a number in [0, 1]");
        return false;
      }
    }
    else if (key == "boundary")
    {
      if (!v.isString() ||
        (v.asString() != "none" && v.asString() != "silhouette" && v.asString() != "surface"))
      {
        vtkErrorMacro("tf.json: boundary must be \"none\", \"silhouette\" or \"surface\"");
        return false;
      }
    }
    else if (key == "boundary_color" || key == "background")
    {
      if (!IsUnitColor(v))
      {
        vtkErrorMacro("tf.json: " << key << " must be [r, g, b] in [0, 1]");
        return false;
      }
    }
    else if (key == "unit_distance")
    {
      if (!v.isNumeric() || !(v.asDouble() > 0.0) || !std::isfinite(v.asDouble()))
      {
        vtkErrorMacro("tf.json: unit_distance must be a positive number");
        return false;
      }
    }
    else if (key == "opacity")
    {
      if (root.isMember("doi"))
      {
        vtkErrorMacro("tf.json: give either \"doi\" or \"opacity\", not both");
        return false;
      }
      if (!v.isArray() || v.empty())
      {
        vtkErrorMacro("tf.json: opacity must be a non-empty list of [x, d]");
        return false;
      }
      double last = -VTK_DOUBLE_MAX;
      for (const auto& row : v)
      {
        if (!IsNumberVector(row, 2) || !std::isfinite(row[0].asDouble()) ||
          row[1].asDouble() < 0.0 || row[1].asDouble() > 1.0)
        {
          vtkErrorMacro("tf.json: opacity rows must be [x, d] numbers with d in [0, 1]");
          return false;
        }
        if (!(row[0].asDouble() > last))
        {
          vtkErrorMacro("tf.json: opacity positions must increase");
          return false;
        }
        last = row[0].asDouble();
      }
    }
    else if (key == "doi")
    {
      // Validate with the DOI filter's own parser, and report its message as ours.
      vtkNew<vtkHybridVolumeDOIFilter> probe;
      vtkNew<vtkCallbackCommand> catcher;
      std::string message;
      catcher->SetClientData(&message);
      catcher->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
        { *static_cast<std::string*>(client) = call ? static_cast<const char*>(call) : ""; });
      probe->AddObserver(vtkCommand::ErrorEvent, catcher);
      Json::StreamWriterBuilder w;
      if (!probe->SetDOIFromJSON(Json::writeString(w, v).c_str()))
      {
        const std::size_t colon = message.rfind("): ");
        vtkErrorMacro(
          "tf.json: " << (colon == std::string::npos ? message : message.substr(colon + 3)));
        return false;
      }
    }
    else
    {
      vtkErrorMacro("tf.json: unknown key \"" << key << "\"");
      return false;
    }
  }

  // Everything is valid: apply, with the documented defaults for absent keys.
  this->ColorMap->RemoveAllPoints();
  if (colormap.empty())
  {
    colormap = { { 0.0, 0.23, 0.30, 0.75 }, { 0.5, 0.87, 0.87, 0.87 }, { 1.0, 0.71, 0.02, 0.15 } };
  }
  for (const auto& r : colormap)
  {
    this->ColorMap->AddRGBPoint(r[0], r[1], r[2], r[3]);
  }
  this->WindowSet = root.isMember("window");
  if (this->WindowSet)
  {
    this->Window[0] = root["window"][0].asDouble();
    this->Window[1] = root["window"][1].asDouble();
  }
  this->OpticalModel = root.get("optical_model", "emission-absorption").asString() == "iso"
    ? ISO
    : EMISSION_ABSORPTION;
  this->FocusOpacity = root.get("focus_opacity", 0.8).asDouble();
  this->ContextOpacity = root.get("context_opacity", 0.3).asDouble();
  this->ContextLuminance = root.get("context_luminance", 0.0).asDouble();
  const std::string boundary = root.get("boundary", "silhouette").asString();
  this->BoundaryMode = boundary == "none"
    ? BOUNDARY_NONE
    : (boundary == "surface" ? BOUNDARY_SURFACE : BOUNDARY_SILHOUETTE);
  for (int c = 0; c < 3; ++c)
  {
    this->BoundaryColor[c] =
      root.isMember("boundary_color") ? root["boundary_color"][c].asDouble() : 1.0;
    this->Background[c] = root.isMember("background") ? root["background"][c].asDouble() : 0.0;
  }
  this->UnitDistanceSet = root.isMember("unit_distance");
  this->UnitDistance = root.get("unit_distance", 1.0).asDouble();
  Json::StreamWriterBuilder w;
  w["indentation"] = "";
  this->DOIJSON = root.isMember("doi") ? Json::writeString(w, root["doi"]) : std::string();
  this->OpacityDOI = root.isMember("opacity");
  this->OpacityMap->RemoveAllPoints();
  for (const auto& row : root["opacity"])
  {
    this->OpacityMap->AddPoint(row[0].asDouble(), row[1].asDouble());
  }
  this->Modified();
  return true;
}

bool vtkHybridVolumeScene::LoadCamera(const char* path)
{
  std::string text;
  if (!ReadFile(path, text))
  {
    vtkErrorMacro("cannot read camera file '" << (path ? path : "") << "'");
    return false;
  }
  return this->ParseCamera(text.c_str());
}

bool vtkHybridVolumeScene::ParseCamera(const char* jsonText)
{
  Json::Value root;
  std::string errors;
  if (!ParseJSON(jsonText, root, errors) || !root.isObject())
  {
    vtkErrorMacro("camera.json: not valid JSON (" << errors << ")");
    return false;
  }
  for (const auto& key : root.getMemberNames())
  {
    const Json::Value& v = root[key];
    if (key == "position" || key == "focal_point" || key == "view_up")
    {
      if (!IsNumberVector(v, 3))
      {
        vtkErrorMacro("camera.json: " << key << " must be [x, y, z]");
        return false;
      }
    }
    else if (key == "view_angle")
    {
      if (!v.isNumeric() || !(v.asDouble() > 0.0 && v.asDouble() < 180.0))
      {
        vtkErrorMacro("camera.json: view_angle must be in (0, 180) degrees");
        return false;
      }
    }
    else if (key == "size")
    {
      if (!v.isArray() || v.size() != 2 || !v[0].isInt() || !v[1].isInt() || v[0].asInt() < 1 ||
        v[1].asInt() < 1 || v[0].asInt() > 16384 || v[1].asInt() > 16384)
      {
        vtkErrorMacro("camera.json: size must be [width, height], integers in 1..16384");
        return false;
      }
    }
    else
    {
      vtkErrorMacro("camera.json: unknown key \"" << key << "\"");
      return false;
    }
  }
  auto vec = [&](const char* key, const double def[3], double out[3])
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c] = root.isMember(key) ? root[key][c].asDouble() : def[c];
    }
  };
  const double defPos[3] = { 0, 0, 10 }, defFocal[3] = { 0, 0, 0 }, defUp[3] = { 0, 1, 0 };
  double pos[3], focal[3], up[3];
  vec("position", defPos, pos);
  vec("focal_point", defFocal, focal);
  vec("view_up", defUp, up);
  double dir[3] = { focal[0] - pos[0], focal[1] - pos[1], focal[2] - pos[2] };
  double side[3];
  vtkMath::Cross(dir, up, side);
  if (vtkMath::Norm(dir) == 0.0 ||
    vtkMath::Norm(side) <= 1e-12 * vtkMath::Norm(dir) * vtkMath::Norm(up))
  {
    vtkErrorMacro(
      "camera.json: position equals focal_point, or view_up is parallel to the view direction");
    return false;
  }
  this->Camera->SetPosition(pos);
  this->Camera->SetFocalPoint(focal);
  this->Camera->SetViewUp(up);
  this->Camera->OrthogonalizeViewUp();
  this->Camera->SetViewAngle(root.get("view_angle", 30.0).asDouble());
  this->Camera->SetParallelProjection(false);
  if (root.isMember("size"))
  {
    this->Size[0] = root["size"][0].asInt();
    this->Size[1] = root["size"][1].asInt();
  }
  this->CameraSet = true;
  this->Modified();
  return true;
}

std::string vtkHybridVolumeScene::GetCameraJSON()
{
  Json::Value root;
  auto put = [&](const char* key, const double* v)
  {
    Json::Value a(Json::arrayValue);
    for (int c = 0; c < 3; ++c)
    {
      a.append(v[c]);
    }
    root[key] = a;
  };
  put("position", this->Camera->GetPosition());
  put("focal_point", this->Camera->GetFocalPoint());
  put("view_up", this->Camera->GetViewUp());
  root["view_angle"] = this->Camera->GetViewAngle();
  Json::Value size(Json::arrayValue);
  size.append(this->Size[0]);
  size.append(this->Size[1]);
  root["size"] = size;
  Json::StreamWriterBuilder w;
  w["indentation"] = "";
  return Json::writeString(w, root);
}

void vtkHybridVolumeScene::ResetCamera(const double bounds[6])
{
  // Same placement as vtkRenderer::ResetCamera(bounds): the bounding sphere fits the
  // smaller of the two view angles, looking down -z with +y up.
  double center[3], radius = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    const double h = bounds[2 * i + 1] - bounds[2 * i];
    radius += h * h;
  }
  radius = radius > 0.0 ? 0.5 * std::sqrt(radius) : 0.5;
  const double aspect = static_cast<double>(this->Size[0]) / this->Size[1];
  double angle = vtkMath::RadiansFromDegrees(this->Camera->GetViewAngle());
  if (aspect < 1.0)
  {
    angle = 2.0 * std::atan(std::tan(0.5 * angle) * aspect);
  }
  const double distance = radius / std::sin(0.5 * angle);
  this->Camera->SetFocalPoint(center);
  this->Camera->SetPosition(center[0], center[1], center[2] + distance);
  this->Camera->SetViewUp(0, 1, 0);
  this->Modified();
}

void vtkHybridVolumeScene::GetViewCamera(const double bounds[6], vtkCamera* camera)
{
  if (this->CameraSet)
  {
    camera->DeepCopy(this->Camera);
    return;
  }
  vtkNew<vtkHybridVolumeScene> reset;
  reset->SetSize(this->Size);
  reset->GetCamera()->SetViewAngle(this->Camera->GetViewAngle());
  reset->ResetCamera(bounds);
  camera->DeepCopy(reset->GetCamera());
}

void vtkHybridVolumeScene::ApplyToProperty(vtkVolumeProperty* property, const double window[2])
{
  // The CTF's node range is the window: end nodes at 0 and 1 (the map is constant
  // beyond its first and last control points, so they change nothing).
  vtkNew<vtkColorTransferFunction> ctf;
  vtkColorTransferFunction* map = this->GetColorMap();
  const int n = map->GetSize();
  for (int i = 0; i < n; ++i)
  {
    double node[6];
    map->GetNodeValue(i, node);
    if (i == 0 && node[0] > 0.0)
    {
      ctf->AddRGBPoint(window[0], node[1], node[2], node[3]);
    }
    ctf->AddRGBPoint(window[0] + node[0] * (window[1] - window[0]), node[1], node[2], node[3]);
    if (i == n - 1 && node[0] < 1.0)
    {
      ctf->AddRGBPoint(window[1], node[1], node[2], node[3]);
    }
  }
  if (n == 0)
  {
    ctf->AddRGBPoint(window[0], 0.0, 0.0, 0.0);
    ctf->AddRGBPoint(window[1], 1.0, 1.0, 1.0);
  }
  property->SetColor(ctf);
  // The opacity map on the window axis becomes the property's scalar opacity
  // function in data units, which ScalarOpacityDOI reads (as ParaView's editor sets it).
  vtkNew<vtkPiecewiseFunction> pwf;
  vtkPiecewiseFunction* opacity = this->GetOpacityMap();
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    pwf->AddPoint(window[0] + node[0] * (window[1] - window[0]), node[1]);
  }
  property->SetScalarOpacity(pwf);
}

void vtkHybridVolumeScene::ApplyToRenderer(vtkRenderer* renderer, const double bounds[6])
{
  renderer->SetBackground(this->Background);
  this->GetViewCamera(bounds, renderer->GetActiveCamera());
}

void vtkHybridVolumeScene::GetEffectiveWindow(const double range[2], double window[2]) const
{
  if (this->WindowSet)
  {
    window[0] = this->Window[0];
    window[1] = this->Window[1];
    return;
  }
  window[0] = range[0];
  window[1] = range[1];
  if (!(window[1] > window[0]))
  {
    // A constant field: centre a unit window on it so tf_w is defined (value 0.5).
    window[0] = range[0] - 0.5;
    window[1] = range[0] + 0.5;
  }
}

void vtkHybridVolumeScene::SetUnitDistance(double u)
{
  if (u != this->UnitDistance || !this->UnitDistanceSet)
  {
    this->UnitDistance = u;
    this->UnitDistanceSet = true;
    this->Modified();
  }
}

double vtkHybridVolumeScene::DefaultUnitDistance(const double bounds[6], double meanExtinction)
{
  const double a = bounds[1] - bounds[0], b = bounds[3] - bounds[2], c = bounds[5] - bounds[4];
  const double faces = a * b + b * c + c * a;
  // A flat box (one side 0) has chords of length 0: its largest side instead.
  const double chord =
    a > 0.0 && b > 0.0 && c > 0.0 ? 2.0 * a * b * c / faces : std::max({ a, b, c, 0.0 });
  const double u = chord * meanExtinction;
  return u > 0.0 && std::isfinite(u) ? u : 1.0;
}

double vtkHybridVolumeScene::GetEffectiveUnitDistance(
  vtkDataSet* mesh, vtkDataArray* scalars, int component, vtkDataArray* doi) const
{
  if (this->UnitDistanceSet)
  {
    return this->UnitDistance;
  }
  if (!mesh || !scalars || mesh->GetNumberOfPoints() == 0)
  {
    return 1.0;
  }
  double sum = 0.0;
  vtkIdType count = 0;
  this->GetExtinctionSum(scalars, component, doi, nullptr, nullptr, sum, count);
  return DefaultUnitDistance(mesh->GetBounds(), count > 0 ? sum / count : 0.0);
}

void vtkHybridVolumeScene::GetExtinctionSum(vtkDataArray* scalars, int component,
  vtkDataArray* doi, const double* range, const unsigned char* counted, double& sum,
  vtkIdType& count) const
{
  double own[2];
  if (!range)
  {
    hv::FiniteRange(scalars, component, own);
    range = own;
  }
  hv::OpticalParameters optics;
  optics.OpticalModel = this->OpticalModel == ISO ? hv::OpticalParameters::Iso
                                                  : hv::OpticalParameters::EmissionAbsorption;
  optics.FocusOpacity = this->FocusOpacity;
  optics.UnitDistance = 1.0;
  double window[2];
  this->GetEffectiveWindow(range, window);
  optics.WindowMin = window[0];
  optics.WindowMax = window[1];
  optics.OpacityDOI = !doi && this->DOIJSON.empty() && this->OpacityDOI;
  optics.OpacityMap = hv::WindowAxisNodes(this->OpacityMap);
  const vtkIdType n = scalars->GetNumberOfTuples();
  const bool doiAlong = doi && doi->GetNumberOfTuples() == n;
  sum = 0.0;
  count = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (counted && !counted[i])
    {
      continue;
    }
    const double s = hv::TupleValue(scalars, i, component);
    if (std::isnan(s) || std::isinf(s))
    {
      continue;
    }
    double sigma;
    glm::dvec3 color;
    hv::EvaluateOptics(optics, s, doiAlong ? doi->GetComponent(i, 0) : 1.0, sigma, color);
    sum += sigma;
    ++count;
  }
}

void vtkHybridVolumeScene::SetDOIJSON(const std::string& json)
{
  if (json != this->DOIJSON)
  {
    this->DOIJSON = json;
    this->Modified();
  }
}

bool vtkHybridVolumeScene::ConfigureDOIFilter(vtkHybridVolumeDOIFilter* filter) const
{
  if (this->DOIJSON.empty())
  {
    filter->SetInputDOIArrayName(nullptr);
    filter->RemoveAllBrushes();
    return true;
  }
  return filter->SetDOIFromJSON(this->DOIJSON.c_str());
}

bool vtkHybridVolumeScene::FillVolumeProperty(vtkVolumeProperty* property, const double range[2],
  const char* scalarArrayName, bool extinctionOpacity, double unitDistance, int samples) const
{
  vtkNew<vtkHybridVolumeDOIFilter> doi;
  if (!this->ConfigureDOIFilter(doi))
  {
    return false;
  }
  const bool opacityDOI = this->DOIJSON.empty() && this->OpacityDOI;
  const bool constantDOI = this->DOIJSON.empty() && !this->OpacityDOI;
  if (!constantDOI && !opacityDOI && !doi->IsFunctionOfArray(scalarArrayName))
  {
    vtkErrorMacro("the DOI is not a function of '" << (scalarArrayName ? scalarArrayName : "")
                                                   << "' alone: VTK's mappers cannot render it");
    return false;
  }
  if (this->OpticalModel != EMISSION_ABSORPTION)
  {
    vtkErrorMacro("only the emission-absorption model has a vtkVolumeProperty equivalent");
    return false;
  }
  double window[2];
  this->GetEffectiveWindow(range, window);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  samples = std::max(2, samples);
  for (int i = 0; i < samples; ++i)
  {
    const double s = range[0] + (range[1] - range[0]) * i / (samples - 1.0);
    const double x = (s - window[0]) / (window[1] - window[0]);
    const double d =
      constantDOI ? 1.0 : (opacityDOI ? this->OpacityMap->GetValue(x) : doi->EvaluateBrushes(s));
    const double v = std::min(1.0, std::max(0.0, x));
    double tf[3];
    this->ColorMap->GetColor(v, tf);
    const double a = d * this->FocusOpacity;
    color->AddRGBPoint(s, d * tf[0] + (1 - d) * this->ContextLuminance,
      d * tf[1] + (1 - d) * this->ContextLuminance, d * tf[2] + (1 - d) * this->ContextLuminance);
    opacity->AddPoint(s, extinctionOpacity ? -std::log(1.0 - std::min(a, 1.0 - 1e-6)) : a);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
  return true;
}

void vtkHybridVolumeScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpticalModel: " << (this->OpticalModel == ISO ? "iso" : "emission-absorption")
     << "\n";
  os << indent << "FocusOpacity: " << this->FocusOpacity << "\n";
  os << indent << "ContextOpacity: " << this->ContextOpacity << "\n";
  os << indent << "ContextLuminance: " << this->ContextLuminance << "\n";
  os << indent << "BoundaryMode: " << this->BoundaryMode << "\n";
  os << indent << "UnitDistance: " << this->UnitDistance
     << (this->UnitDistanceSet ? "" : " (from the mesh bounds)") << "\n";
  os << indent << "Window: " << this->Window[0] << " " << this->Window[1]
     << (this->WindowSet ? "" : " (array range)") << "\n";
  os << indent << "DOI: "
     << (!this->DOIJSON.empty() ? this->DOIJSON
                                : (this->OpacityDOI ? "the opacity map" : "1 everywhere"))
     << "\n";
  os << indent << "Camera: " << (this->CameraSet ? "set" : "reset to bounds") << "\n";
}
