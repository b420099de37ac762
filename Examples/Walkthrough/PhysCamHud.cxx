// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamHud.h"

#include "PhysCamSliders.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkActor2D.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace physcam
{
namespace walkthrough
{
namespace
{
using Parameters = vtkPhysicalCameraParameters;

using namespace physcam::sliders;
constexpr int NumberOfSliders = Count;

struct Slider
{
  const physcam::sliders::Spec* Spec = nullptr;
  const Hud::Valuator* Own = nullptr; // or one of the application's
  int Page = 0;
  int Row = 0;
  vtkSmartPointer<vtkSliderWidget> Widget;
  vtkSmartPointer<vtkSliderRepresentation2D> Representation;
  physcam::sliders::Scale Scale;
  bool Dragging = false;
  double Shown = -1.0; // the value the title shows
};
} // namespace

struct Hud::Internals
{
  vtkRenderer* Renderer = nullptr;
  vtkWeakPointer<vtkInteractorStylePhysicalCamera> Style;
  vtkNew<vtkTextActor> Status;
  vtkNew<vtkTextActor> RegimeLabel;
  vtkSmartPointer<vtkTextActor> Tags[6];
  vtkNew<vtkTextActor> ContactTag; // red while the body touches a surface
  vtkNew<vtkTextActor> TargetTag;  // what the controller moves, when not the camera
  std::string TargetName;
  // Contacts begun since the HUD last drew: a touch shorter than a frame is shown too.
  bool ContactSinceUpdate = false;
  vtkNew<vtkCallbackCommand> ContactObserver;
  vtkNew<vtkTextActor> Keys;
  vtkNew<vtkTextActor> Message;
  std::vector<Slider> Sliders;
  vtkNew<vtkActor2D> Panel; // a dark veil behind the sliders, for their titles
  vtkNew<vtkCallbackCommand> SliderCommand;
  bool SlidersVisible = true;
  int Page = 0;
  // The application's pages: titles and valuators (the sliders point into them).
  std::vector<std::pair<std::string, std::vector<Hud::Valuator>>> OwnPages;
  std::function<void(const std::string&)> Changed;
  double FrameRate = 0.0;
  std::string Description;
  std::string LengthUnit;
  std::string StatusText;
  std::chrono::steady_clock::time_point MessageTime;
  int Width = 800, Height = 600;

  double PositionOf(Slider& s, double value)
  {
    if (!s.Own)
    {
      return s.Scale.PositionOf(value);
    }
    const Hud::Valuator& v = *s.Own;
    double position = v.Switch ? (value >= 0.5 ? 1.0 : 0.0)
      : v.Logarithmic          ? std::log(std::max(value, v.Min) / v.Min) / std::log(v.Max / v.Min)
                               : (value - v.Min) / (v.Max - v.Min);
    return std::max(0.0, std::min(1.0, position));
  }

  double ValueAt(const Hud::Valuator& v, double position) const
  {
    if (v.Switch)
    {
      return position >= 0.5 ? 1.0 : 0.0;
    }
    return v.Logarithmic ? v.Min * std::pow(v.Max / v.Min, position)
                         : v.Min + position * (v.Max - v.Min);
  }

  double ValueOf(const Slider& s) const
  {
    if (s.Own)
    {
      return s.Own->Get();
    }
    double v[3];
    GetValue(*s.Spec, this->Style->GetParameters(), v);
    return Largest(v);
  }

  void Centre(Slider& s)
  {
    if (!s.Own)
    {
      s.Scale.CentreOn(*s.Spec, this->Style->GetParameters());
    }
  }

  // A slider moved: all axes scaled together (their ratios kept), or all set
  // when they were all zero; one of the application's set as its scale says.
  void Apply(Slider& s)
  {
    if (s.Own)
    {
      s.Own->Set(this->ValueAt(*s.Own, s.Representation->GetValue()));
    }
    else
    {
      physcam::sliders::Apply(
        *s.Spec, s.Scale, this->Style->GetParameters(), s.Representation->GetValue());
    }
    this->Title(s);
  }

  std::string TitleOf(const Slider& s) const
  {
    if (!s.Own)
    {
      return physcam::sliders::Title(*s.Spec, this->Style->GetParameters());
    }
    const double value = s.Own->Get();
    return s.Own->Name +
      (s.Own->Switch ? (value >= 0.5 ? "  on" : "  off") : "  " + FormatValue(value));
  }

  void Title(Slider& s)
  {
    const double value = this->ValueOf(s);
    if (value != s.Shown)
    {
      s.Representation->SetTitleText(this->TitleOf(s).c_str());
      s.Shown = value;
    }
  }

  int PageCount() const { return Pages + static_cast<int>(this->OwnPages.size()); }

  void LayOut()
  {
    const double h = this->Height;
    this->Status->SetPosition(10, h - 30);
    this->Message->SetPosition(10, h - 78);
    this->RegimeLabel->SetPosition(10, h - 54);
    for (int a = 0; a < 6; ++a)
    {
      this->Tags[a]->SetPosition(84 + 34 * a, h - 54);
    }
    this->ContactTag->SetPosition(84 + 34 * 6 + 24, h - 54);
    this->TargetTag->SetPosition(10, h - 102);
    this->Keys->SetPosition(10, 150);
    for (int k = 0; k < static_cast<int>(this->Sliders.size()); ++k)
    {
      vtkSliderRepresentation2D* r = this->Sliders[k].Representation;
      const double y = 0.86 - 0.1 * this->Sliders[k].Row;
      r->GetPoint1Coordinate()->SetValue(0.76, y);
      r->GetPoint2Coordinate()->SetValue(0.97, y);
    }
  }
};

Hud::Hud()
  : Impl(new Internals)
{
}

Hud::~Hud()
{
  for (Slider& s : this->Impl->Sliders)
  {
    s.Widget->EnabledOff();
  }
  if (this->Impl->Style)
  {
    this->Impl->Style->RemoveObserver(this->Impl->ContactObserver);
  }
}

int Hud::GetNumberOfSliders()
{
  return NumberOfSliders;
}

const char* Hud::GetSliderName(int k)
{
  return k >= 0 && k < NumberOfSliders ? Specs[k].Name : "";
}

void Hud::Attach(vtkRenderer* renderer, vtkInteractorStylePhysicalCamera* style)
{
  Internals& impl = *this->Impl;
  impl.Renderer = renderer;
  impl.Style = style;
  impl.ContactObserver->SetClientData(&impl);
  impl.ContactObserver->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<Internals*>(client)->ContactSinceUpdate = true; });
  style->AddObserver(vtkInteractorStylePhysicalCamera::ContactEvent, impl.ContactObserver);
  auto styleText = [](vtkTextActor* actor, int size, double r, double g, double b)
  {
    vtkTextProperty* p = actor->GetTextProperty();
    p->SetFontSize(size);
    p->SetColor(r, g, b);
    p->SetShadow(1);
    p->SetFontFamilyToArial();
  };
  styleText(impl.Status, 17, 1.0, 1.0, 0.88);
  styleText(impl.Message, 15, 0.6, 1.0, 0.6);
  styleText(impl.RegimeLabel, 15, 1.0, 1.0, 0.88);
  impl.RegimeLabel->SetInput("regimes");
  styleText(impl.Keys, 14, 1.0, 1.0, 1.0);
  impl.Keys->GetTextProperty()->SetFontFamilyToCourier();
  impl.Keys->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  impl.Keys->GetTextProperty()->SetBackgroundOpacity(0.6);
  impl.Keys->SetInput("Walkthrough\n"
                      "V  sliders on/off     P  save parameters     O  load them\n"
                      "B  bind the parameters to the file opened (restored when it is)\n"
                      "Page Down / Page Up  sliders' pages     I / L  a volume's view / slices\n"
                      "C  record the camera path / stop and export it     Print  screenshot\n"
                      "T  next target: camera, flashlight, sculpture, orbit\n"
                      "Device buttons: 1 brake, 2 next preset, 3 next target");
  impl.Keys->SetVisibility(false);
  const char* names[6] = { "x", "y", "z", "rx", "ry", "rz" };
  for (int a = 0; a < 6; ++a)
  {
    impl.Tags[a] = vtkSmartPointer<vtkTextActor>::New();
    styleText(impl.Tags[a], 15, 1.0, 1.0, 1.0);
    impl.Tags[a]->GetTextProperty()->SetShadow(0);
    impl.Tags[a]->GetTextProperty()->SetBackgroundOpacity(0.85);
    impl.Tags[a]->GetTextProperty()->SetJustificationToCentered();
    impl.Tags[a]->SetInput(names[a]);
    renderer->AddViewProp(impl.Tags[a]);
  }
  styleText(impl.ContactTag, 15, 1.0, 1.0, 1.0);
  impl.ContactTag->GetTextProperty()->SetShadow(0);
  impl.ContactTag->GetTextProperty()->SetBackgroundOpacity(0.85);
  impl.ContactTag->GetTextProperty()->SetJustificationToCentered();
  impl.ContactTag->SetInput("contact");
  impl.ContactTag->SetVisibility(false);
  renderer->AddViewProp(impl.ContactTag);
  styleText(impl.TargetTag, 15, 0.1, 0.08, 0.0);
  impl.TargetTag->GetTextProperty()->SetShadow(0);
  impl.TargetTag->GetTextProperty()->SetBackgroundColor(0.98, 0.8, 0.25);
  impl.TargetTag->GetTextProperty()->SetBackgroundOpacity(0.9);
  impl.TargetTag->SetVisibility(false);
  renderer->AddViewProp(impl.TargetTag);
  renderer->AddViewProp(impl.Status);
  renderer->AddViewProp(impl.Message);
  renderer->AddViewProp(impl.RegimeLabel);
  renderer->AddViewProp(impl.Keys);
  impl.LayOut();
}

void Hud::SetTargetName(const std::string& name)
{
  Internals& impl = *this->Impl;
  impl.TargetName = name;
  impl.TargetTag->SetInput(name.empty() ? "" : ("moving: " + name).c_str());
  impl.TargetTag->SetVisibility(!name.empty());
}

std::string Hud::GetTargetText() const
{
  return this->Impl->TargetName.empty() ? "" : "moving: " + this->Impl->TargetName;
}

void Hud::CreateSliders(vtkRenderWindowInteractor* interactor)
{
  Internals& impl = *this->Impl;
  if (!impl.Style || !impl.Sliders.empty())
  {
    return;
  }
  impl.SliderCommand->SetClientData(this->Impl.get());
  impl.SliderCommand->SetCallback(
    [](vtkObject* caller, unsigned long event, void* client, void*)
    {
      auto* self = static_cast<Internals*>(client);
      for (Slider& s : self->Sliders)
      {
        if (s.Widget.Get() == caller)
        {
          s.Dragging = event != vtkCommand::EndInteractionEvent;
          if (event == vtkCommand::InteractionEvent)
          {
            self->Apply(s);
          }
          if (event == vtkCommand::EndInteractionEvent && self->Changed)
          {
            self->Changed(self->TitleOf(s));
          }
        }
      }
    });
  int own = 0;
  for (const auto& page : impl.OwnPages)
  {
    own += static_cast<int>(page.second.size());
  }
  impl.Sliders.resize(NumberOfSliders + own);
  for (int k = 0; k < NumberOfSliders + own; ++k)
  {
    Slider& s = impl.Sliders[k];
    if (k < NumberOfSliders)
    {
      s.Spec = &Specs[k];
      s.Page = k / PageSize;
      s.Row = k % PageSize;
    }
    else
    {
      int index = k - NumberOfSliders;
      int page = 0;
      while (index >= static_cast<int>(impl.OwnPages[page].second.size()))
      {
        index -= static_cast<int>(impl.OwnPages[page++].second.size());
      }
      s.Own = &impl.OwnPages[page].second[index];
      s.Page = Pages + page;
      s.Row = index;
    }
    s.Representation = vtkSmartPointer<vtkSliderRepresentation2D>::New();
    vtkSliderRepresentation2D* r = s.Representation;
    r->SetMinimumValue(0.0);
    r->SetMaximumValue(1.0);
    // In the HUD's renderer's viewport, as the panel behind them: beside the
    // slices of a volume they stay in the 3D view.
    r->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedViewport();
    r->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    r->SetShowSliderLabel(false);
    r->SetSliderLength(0.025);
    r->SetSliderWidth(0.03);
    r->SetTubeWidth(0.008);
    r->SetEndCapLength(0.006);
    r->SetEndCapWidth(0.03);
    r->SetTitleHeight(0.022);
    r->GetTitleProperty()->SetColor(1.0, 1.0, 0.88);
    r->GetTitleProperty()->SetShadow(1);
    r->GetTitleProperty()->SetBold(0);
    r->GetTubeProperty()->SetColor(0.75, 0.75, 0.8);
    r->GetSliderProperty()->SetColor(0.95, 0.6, 0.2);
    r->GetCapProperty()->SetColor(0.75, 0.75, 0.8);
    impl.Centre(s);
    s.Widget = vtkSmartPointer<vtkSliderWidget>::New();
    s.Widget->SetInteractor(interactor);
    s.Widget->SetRepresentation(r);
    s.Widget->SetAnimationModeToJump();
    s.Widget->SetCurrentRenderer(impl.Renderer);
    s.Widget->SetDefaultRenderer(impl.Renderer);
    s.Widget->AddObserver(vtkCommand::StartInteractionEvent, impl.SliderCommand);
    s.Widget->AddObserver(vtkCommand::InteractionEvent, impl.SliderCommand);
    s.Widget->AddObserver(vtkCommand::EndInteractionEvent, impl.SliderCommand);
  }
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0.745, 0.085, 0.0);
  corners->InsertNextPoint(0.985, 0.085, 0.0);
  corners->InsertNextPoint(0.985, 0.895, 0.0);
  corners->InsertNextPoint(0.745, 0.895, 0.0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  quad->InsertNextCell(4, ids);
  vtkNew<vtkPolyData> panel;
  panel->SetPoints(corners);
  panel->SetPolys(quad);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> panelMapper;
  panelMapper->SetInputData(panel);
  panelMapper->SetTransformCoordinate(normalized);
  impl.Panel->SetMapper(panelMapper);
  impl.Panel->GetProperty()->SetColor(0.0, 0.0, 0.0);
  impl.Panel->GetProperty()->SetOpacity(0.45);
  impl.Renderer->AddViewProp(impl.Panel);
  impl.LayOut();
  this->SetSlidersVisible(impl.SlidersVisible);
  this->Update();
}

void Hud::SetSlidersVisible(bool visible)
{
  Internals& impl = *this->Impl;
  impl.SlidersVisible = visible;
  impl.Panel->SetVisibility(visible && !impl.Sliders.empty());
  for (Slider& s : impl.Sliders)
  {
    s.Widget->SetEnabled(visible && s.Page == impl.Page ? 1 : 0);
  }
}

void Hud::SetSliderPage(int page)
{
  const int pages = this->Impl->PageCount();
  this->Impl->Page = ((page % pages) + pages) % pages;
  this->SetSlidersVisible(this->Impl->SlidersVisible);
}

int Hud::GetSliderPage() const
{
  return this->Impl->Page;
}

int Hud::GetNumberOfSliderPages() const
{
  return this->Impl->PageCount();
}

std::string Hud::GetSliderPageTitle(int page) const
{
  const Internals& impl = *this->Impl;
  std::string names;
  if (page >= 0 && page < Pages)
  {
    for (int k = page * PageSize; k < std::min(Count, (page + 1) * PageSize); ++k)
    {
      names += std::string(names.empty() ? "" : ", ") + Specs[k].Name;
    }
  }
  else if (page >= Pages && page < impl.PageCount())
  {
    names = impl.OwnPages[page - Pages].first;
  }
  return "sliders " + std::to_string(page + 1) + " of " + std::to_string(impl.PageCount()) + ": " +
    names;
}

void Hud::AddValuatorPage(const std::string& title, const std::vector<Valuator>& valuators)
{
  std::vector<Valuator> page(
    valuators.begin(), valuators.begin() + std::min<std::size_t>(valuators.size(), PageSize));
  this->Impl->OwnPages.emplace_back(title, std::move(page));
}

void Hud::SetChangedCallback(std::function<void(const std::string&)> changed)
{
  this->Impl->Changed = std::move(changed);
}

bool Hud::GetSlidersVisible() const
{
  return this->Impl->SlidersVisible;
}

void Hud::SetSliderPosition(int k, double position)
{
  Internals& impl = *this->Impl;
  if (k < 0 || k >= static_cast<int>(impl.Sliders.size()))
  {
    return;
  }
  Slider& s = impl.Sliders[k];
  s.Representation->SetValue(std::max(0.0, std::min(1.0, position)));
  impl.Apply(s);
}

double Hud::GetSliderPosition(int k) const
{
  const Internals& impl = *this->Impl;
  if (k < 0 || k >= static_cast<int>(impl.Sliders.size()))
  {
    return 0.0;
  }
  return impl.Sliders[k].Representation->GetValue();
}

void Hud::SetFrameRate(double framesPerSecond)
{
  this->Impl->FrameRate = framesPerSecond;
}

void Hud::SetMessage(const std::string& message)
{
  this->Impl->Message->SetInput(message.c_str());
  this->Impl->MessageTime = std::chrono::steady_clock::now();
}

void Hud::SetLengthUnit(const std::string& unit)
{
  this->Impl->LengthUnit = unit;
}

void Hud::SetSceneDescription(const std::string& description)
{
  this->Impl->Description = description;
}

void Hud::Resize(int width, int height)
{
  this->Impl->Width = width;
  this->Impl->Height = height;
  this->Impl->LayOut();
}

std::string Hud::GetStatusText() const
{
  return this->Impl->StatusText;
}

void Hud::Update()
{
  Internals& impl = *this->Impl;
  if (!impl.Style)
  {
    return;
  }
  vtkInteractorStylePhysicalCamera* style = impl.Style;
  Parameters* parameters = style->GetParameters();
  double v[3], w[3];
  style->GetLinearVelocity(v);
  style->GetAngularVelocity(w);
  double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (speed < 1e-5 * parameters->GetCharacteristicLength())
  {
    speed = 0.0; // at rest, not a creep in the last digits
  }
  const double turn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * 180.0 / M_PI;
  char text[512];
  int n =
    std::snprintf(text, sizeof(text), "%s   %.3g %s/s   %.0f deg/s", parameters->GetMetaphorName(),
      speed, impl.LengthUnit.empty() ? "units" : impl.LengthUnit.c_str(), turn);
  if (style->GetViscosityField())
  {
    n += std::snprintf(
      text + n, sizeof(text) - n, "   viscosity x%.2f", style->GetViscosityFieldValue());
  }
  // The body: it has a radius and something to collide with.
  const bool body = parameters->GetCollisionRadius() > 0.0 &&
    (style->GetCollisionField() != nullptr || style->GetCollideWithScene());
  if (body && parameters->GetGravity() > 0.0)
  {
    // The floor under the foot: its height along world up.
    const double floor = style->GetFloorDistance();
    if (std::isfinite(floor))
    {
      double eye[3], up[3];
      impl.Renderer->GetActiveCamera()->GetPosition(eye);
      parameters->GetWorldUp(up);
      double height = eye[0] * up[0] + eye[1] * up[1] + eye[2] * up[2] - floor;
      if (std::fabs(height) < 0.005)
      {
        height = 0.0; // not "-0.00"
      }
      n += std::snprintf(text + n, sizeof(text) - n, "   floor %.2f %s%s", height,
        impl.LengthUnit.empty() ? "units" : impl.LengthUnit.c_str(),
        style->GetOnFloor() ? "" : " (falling)");
    }
    else
    {
      n += std::snprintf(text + n, sizeof(text) - n, "   no floor (falling)");
    }
  }
  if (style->GetBrake())
  {
    n += std::snprintf(text + n, sizeof(text) - n, "   BRAKE");
  }
  if (impl.FrameRate > 0.0)
  {
    n += std::snprintf(text + n, sizeof(text) - n, "   %.0f fps", impl.FrameRate);
  }
  if (!impl.Description.empty())
  {
    std::snprintf(text + n, sizeof(text) - n, "   |  %s", impl.Description.c_str());
  }
  impl.StatusText = text;
  impl.Status->SetInput(text);

  // The regimes: static blue, dynamic orange, locked or kept grey.
  for (int a = 0; a < 6; ++a)
  {
    const bool rotation = a >= 3;
    const int axis = a % 3;
    const bool locked = rotation ? parameters->IsRotationConstrained(axis)
                                 : parameters->IsTranslationConstrained(axis);
    const bool isStatic =
      rotation ? style->GetRotationStatic(axis) : style->GetTranslationStatic(axis);
    vtkTextProperty* p = impl.Tags[a]->GetTextProperty();
    if (locked)
    {
      p->SetBackgroundColor(0.35, 0.35, 0.35);
      p->SetColor(0.7, 0.7, 0.7);
    }
    else if (isStatic)
    {
      p->SetBackgroundColor(0.16, 0.32, 0.62);
      p->SetColor(1.0, 1.0, 1.0);
    }
    else
    {
      p->SetBackgroundColor(0.92, 0.5, 0.1);
      p->SetColor(0.0, 0.0, 0.0);
    }
  }
  // The contact tag, while there is a body: red while it touches a surface,
  // grey otherwise.
  impl.ContactTag->SetVisibility(body);
  vtkTextProperty* contact = impl.ContactTag->GetTextProperty();
  const bool touching = style->GetInContact() || impl.ContactSinceUpdate;
  impl.ContactSinceUpdate = false;
  if (touching)
  {
    contact->SetBackgroundColor(0.8, 0.15, 0.12);
    contact->SetColor(1.0, 1.0, 1.0);
  }
  else
  {
    contact->SetBackgroundColor(0.35, 0.35, 0.35);
    contact->SetColor(0.7, 0.7, 0.7);
  }
  impl.Keys->SetVisibility(style->GetHelpVisible());
  if (std::chrono::steady_clock::now() - impl.MessageTime > std::chrono::seconds(4))
  {
    impl.Message->SetInput("");
  }

  // The sliders follow the parameters (a preset, a loaded file), except the
  // one being dragged.
  for (Slider& s : impl.Sliders)
  {
    if (s.Dragging)
    {
      continue;
    }
    const double value = impl.ValueOf(s);
    if (value != s.Shown)
    {
      s.Representation->SetValue(impl.PositionOf(s, value));
      impl.Title(s);
    }
  }
}

} // namespace walkthrough
} // namespace physcam
