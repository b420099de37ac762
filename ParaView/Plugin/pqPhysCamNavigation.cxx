// SPDX-License-Identifier: BSD-3-Clause
#include "pqPhysCamNavigation.h"

#include "PhysCamCameraTrack.h"

#include "PhysCamInputPipeline.h"
#include "PhysCamKeyTimeline.h"
#include "PhysCamMemory.h"
#include "PhysCamServerClock.h"
#include "PhysCamXKeyState.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraController.h"
#include "vtkPhysicalCameraInputSource.h"
#include "vtkPhysicalCameraParameters.h"
#include "vtkSpaceballDevice.h"

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqCoreUtilities.h>
#include <pqDataRepresentation.h>
#include <pqOutputPort.h>
#include <pqPipelineSource.h>
#include <pqQVTKWidgetBase.h>
#include <pqRecentlyUsedResourcesList.h>
#include <pqRenderView.h>
#include <pqServerResource.h>
#include <pqSettings.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVDataInformation.h>
#include <vtkPVXMLElement.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxyLocator.h>
#include <vtkSMRenderViewProxy.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLocale>
#include <QMainWindow>
#include <QRect>
#include <QStatusBar>
#include <QTextStream>
#include <QWidget>
#include <QWindow>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
pqPhysCamNavigation* Instance = nullptr;

// Whether a button action sets the camera by itself (ParaView's reset here).
bool ResetsTheCamera(int action)
{
  return action == vtkInteractorStylePhysicalCamera::ACTION_RESET_VIEW ||
    action == vtkInteractorStylePhysicalCamera::ACTION_FIT_SCENE;
}

// A touch that woke the plugin counts from its own time if that is at most
// as long ago as the controller's longest catch-up; an older one, from now.
double MaxWakeLagSeconds()
{
  return vtkPhysicalCameraController::GetMaximumCatchUpSeconds();
}

// A Qt key as the library's key table names keys (X keysyms): "w", "Up", ...
std::string KeyName(int key)
{
  switch (key)
  {
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Space:
      return "space";
    default:
      break;
  }
  if (key >= Qt::Key_A && key <= Qt::Key_Z)
  {
    return std::string(1, static_cast<char>('a' + (key - Qt::Key_A)));
  }
  if (key >= Qt::Key_0 && key <= Qt::Key_9)
  {
    return std::string(1, static_cast<char>('0' + (key - Qt::Key_0)));
  }
  return "";
}

// The binding of a Qt key in the library's one table (PhysCamKeyBindings.h), or -1.
int BindingOf(int key)
{
  return physcam::BindingOf(KeyName(key));
}

// Whether a Qt key is the library's command key.
bool IsCommand(int key, physcam::KeyCommand command)
{
  return physcam::CommandOf(KeyName(key)) == command;
}

// What a VTK error or warning says, without the file, line and object that
// vtkErrorMacro puts before it ("ERROR: In F, line N\nCLASS (0x...): what").
QString ErrorText(const char* message)
{
  QString text = QString::fromUtf8(message ? message : "").trimmed();
  const int object = text.indexOf("): ");
  return object >= 0 ? text.mid(object + 3).trimmed() : text;
}

// The camera's position, focal point and view up.
std::array<double, 9> PoseOf(vtkCamera* camera)
{
  std::array<double, 9> pose;
  camera->GetPosition(pose.data());
  camera->GetFocalPoint(pose.data() + 3);
  camera->GetViewUp(pose.data() + 6);
  return pose;
}
} // namespace

pqPhysCamNavigation::pqPhysCamNavigation(QObject* parent)
  : QObject(parent)
{
  this->Engine = vtkSmartPointer<vtkInteractorStylePhysicalCamera>::New();
  this->Engine->AutoCharacteristicLengthOff();
  // A source's button set to reset the camera: ParaView's reset, after the
  // Advance whose step took the press (the model writes the camera until then).
  vtkNew<vtkCallbackCommand> buttons;
  buttons->SetClientData(this);
  buttons->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* data)
    {
      auto* self = static_cast<pqPhysCamNavigation*>(client);
      const int* change = static_cast<const int*>(data);
      if (change && change[1] && change[0] >= 0 && change[0] < 2 && self->ButtonResets[change[0]])
      {
        self->ResetAsked = change[0] + 1;
      }
    });
  this->Engine->AddObserver(vtkInteractorStylePhysicalCamera::SourceButtonEvent, buttons);
  this->Timer.setTimerType(Qt::PreciseTimer);
  this->Timer.setInterval(16);
  connect(&this->Timer, &QTimer::timeout, this, &pqPhysCamNavigation::tick);
  this->Clock.start();
  this->SteadyAtClockStart = vtkPhysicalCameraController::GetSteadyTime() - this->clockNow();
  this->ReportFile = QString::fromLocal8Bit(qgetenv("PHYSCAM_PARAVIEW_REPORT"));
}

pqPhysCamNavigation::~pqPhysCamNavigation()
{
  if (Instance == this)
  {
    Instance = nullptr;
  }
}

pqPhysCamNavigation* pqPhysCamNavigation::instance()
{
  return Instance;
}

vtkInteractorStylePhysicalCamera* pqPhysCamNavigation::model() const
{
  return this->Engine;
}

bool pqPhysCamNavigation::isMoving() const
{
  return this->Moving;
}

void pqPhysCamNavigation::startup()
{
  Instance = this;
  // The model, for the Python shell (physcam_paraview's
  // vtkInteractorStylePhysicalCamera.GetApplicationStyle()).
  vtkInteractorStylePhysicalCamera::SetApplicationStyle(this->Engine);
  pqSettings* settings = pqApplicationCore::instance()->settings();
  this->Enabled = settings->value("PhysCam/Enabled", true).toBool();
  const QString preset = settings->value("PhysCam/Preset", "flying-vehicle").toString();
  if (!this->setPreset(preset))
  {
    this->setPreset("flying-vehicle");
  }
  qApp->installEventFilter(this);
  connect(&pqActiveObjects::instance(), &pqActiveObjects::viewChanged, this,
    &pqPhysCamNavigation::onViewChanged);
  this->onViewChanged(pqActiveObjects::instance().activeView());
  // A state loaded or saved: its file is the newest of the recent resources
  // once ParaView has added it (after the state's own signal).
  pqApplicationCore* core = pqApplicationCore::instance();
  connect(core, &pqApplicationCore::stateLoaded, this, [this]() { this->StateLoadPending = true; });
  connect(&core->recentlyUsedResources(), &pqRecentlyUsedResourcesList::changed, this,
    &pqPhysCamNavigation::onStateFile);
  this->report(QString("started enabled %1 preset %2").arg(this->Enabled).arg(this->Preset));
  this->openDevice();
}

void pqPhysCamNavigation::onStateFile()
{
  const QList<pqServerResource>& recent =
    pqApplicationCore::instance()->recentlyUsedResources().list();
  if (recent.isEmpty() || recent.front().data("PARAVIEW_STATE") != "1")
  {
    return;
  }
  const QString file = recent.front().path();
  this->StateFile = file;
  if (!this->StateLoadPending)
  {
    return;
  }
  this->StateLoadPending = false;
  if (file == this->RestoredState && this->SinceRestore.isValid() &&
    this->SinceRestore.elapsed() < 2000)
  {
    return; // one load that ParaView announced twice
  }
  this->RestoredState = file;
  this->SinceRestore.start();
  vtkPhysicalCameraParameters* parameters = this->Engine->GetParameters();
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long tag = parameters->AddObserver(vtkCommand::ErrorEvent, quiet);
  const QByteArray bytes = file.toLocal8Bit();
  const int restored = parameters->RestoreBoundTo(bytes.constData());
  parameters->RemoveObserver(tag);
  if (restored == vtkPhysicalCameraParameters::NOT_BOUND)
  {
    return;
  }
  this->KeepBoundParameters = restored == vtkPhysicalCameraParameters::RESTORED;
  const QString text = restored == vtkPhysicalCameraParameters::RESTORED
    ? QString("parameters restored: those bound to %1").arg(file)
    : QString("parameters bound to %1 refused: %2; kept the parameters")
        .arg(file, QString::fromLocal8Bit(parameters->GetLastError()).simplified());
  this->report(text);
  Q_EMIT this->parametersChanged();
  Q_EMIT this->parametersTold(text, restored != vtkPhysicalCameraParameters::RESTORED);
}

bool pqPhysCamNavigation::bindToStateFile()
{
  if (this->StateFile.isEmpty())
  {
    const QString text = "parameters not bound: no state file was loaded or saved yet (save or "
                         "load one to bind the parameters to it)";
    this->report(text);
    Q_EMIT this->parametersTold(text, true);
    return false;
  }
  vtkPhysicalCameraParameters* parameters = this->Engine->GetParameters();
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long tag = parameters->AddObserver(vtkCommand::ErrorEvent, quiet);
  const QByteArray bytes = this->StateFile.toLocal8Bit();
  const bool bound = parameters->BindToFile(bytes.constData());
  parameters->RemoveObserver(tag);
  const QString text = bound
    ? QString("parameters bound to %1: loading it restores them").arg(this->StateFile)
    : QString("parameters not bound to %1: %2")
        .arg(this->StateFile, QString::fromLocal8Bit(parameters->GetLastError()).simplified());
  this->report(text);
  Q_EMIT this->parametersTold(text, !bound);
  return bound;
}

namespace
{
// At rest the device's reader wakes the navigation; its timer looks besides, this often.
constexpr int RestingPollMs = 1000;

// The ranges the device takes (the pipeline's, PhysCamInputPipeline.h).
using Pipeline = physcam::devices::PipelineSettings;
constexpr double DeadZoneRange[2] = { 0.0, Pipeline::MaxDeadZone };
constexpr double SensitivityRange[2] = { 0.0, Pipeline::MaxSensitivity };
constexpr double ExponentRange[2] = { Pipeline::MinExponent, Pipeline::MaxExponent };
// Where ParaView's settings keep them: each axis's own, and before there
// was one, the one of all axes (dead zone) or of their half (sensitivity),
// read when an axis has none.
const char* const DeadZoneKey = "PhysCam/Device/DeadZone";
const char* const SensitivityKeys[2] = { "PhysCam/Device/TranslationSensitivity",
  "PhysCam/Device/RotationSensitivity" };
const char* const AxisNames[6] = { "X", "Y", "Z", "RX", "RY", "RZ" };
QString AxisKey(const char* what, int axis)
{
  return QString("PhysCam/Device/%1%2").arg(what, AxisNames[axis]);
}
const char* const ExponentKey = "PhysCam/Device/ResponseExponent";
const char* const DominantKey = "PhysCam/Device/DominantAxis";
QString InvertKey(int axis)
{
  return AxisKey("Invert", axis);
}
QString ButtonKey(int button)
{
  return QString("PhysCam/Device/Button%1").arg(button + 1);
}

/// v when it is a number within range, else fallback.
double Within(double v, const double range[2], double fallback)
{
  return std::isfinite(v) && v >= range[0] && v <= range[1] ? v : fallback;
}

double KeptNumber(
  const pqSettings* settings, const QString& key, double fallback, const double range[2])
{
  bool ok = false;
  const double v = settings->value(key, fallback).toDouble(&ok);
  return ok ? Within(v, range, fallback) : fallback;
}

// An axis's number: its own key, else the older key of its axes, else fallback.
double KeptAxisNumber(const pqSettings* settings, const QString& key, const QString& older,
  double fallback, const double range[2])
{
  return settings->contains(key) ? KeptNumber(settings, key, fallback, range)
                                 : KeptNumber(settings, older, fallback, range);
}
} // namespace

pqPhysCamNavigation::DeviceSettings pqPhysCamNavigation::defaultDeviceSettings()
{
  // Asked once: a device and a model as they come.
  static const DeviceSettings defaults = []()
  {
    vtkNew<vtkSpaceballDevice> device;
    vtkNew<vtkInteractorStylePhysicalCamera> style;
    DeviceSettings d;
    d.ResponseExponent = device->GetResponseExponent();
    for (int a = 0; a < 6; ++a)
    {
      d.DeadZone[a] = device->GetAxisDeadZone(a);
      d.Sensitivity[a] = device->GetSensitivity(a);
      d.Inverted[a] = device->GetAxisInverted(a);
      d.Enabled[a] = device->GetAxisEnabled(a);
    }
    d.DominantAxis = device->GetDominantAxis();
    d.ButtonAction[0] = style->GetButtonAction(0);
    d.ButtonAction[1] = style->GetButtonAction(1);
    return d;
  }();
  return defaults;
}

pqPhysCamNavigation::DeviceSettings pqPhysCamNavigation::deviceSettings() const
{
  const DeviceSettings d = defaultDeviceSettings();
  const pqSettings* settings = pqApplicationCore::instance()->settings();
  DeviceSettings s;
  for (int a = 0; a < 6; ++a)
  {
    s.DeadZone[a] =
      KeptAxisNumber(settings, AxisKey("DeadZone", a), DeadZoneKey, d.DeadZone[a], DeadZoneRange);
    s.Sensitivity[a] = KeptAxisNumber(settings, AxisKey("Sensitivity", a),
      SensitivityKeys[a < 3 ? 0 : 1], d.Sensitivity[a], SensitivityRange);
  }
  s.ResponseExponent = KeptNumber(settings, ExponentKey, d.ResponseExponent, ExponentRange);
  for (int a = 0; a < 6; ++a)
  {
    s.Inverted[a] = settings->value(InvertKey(a), d.Inverted[a]).toBool();
    s.Enabled[a] = settings->value(AxisKey("On", a), d.Enabled[a]).toBool();
  }
  s.DominantAxis = settings->value(DominantKey, d.DominantAxis).toBool();
  for (int b = 0; b < 2; ++b)
  {
    bool ok = false;
    const int action = settings->value(ButtonKey(b), d.ButtonAction[b]).toInt(&ok);
    s.ButtonAction[b] = ok && action >= vtkInteractorStylePhysicalCamera::ACTION_NONE &&
        action <= vtkInteractorStylePhysicalCamera::ACTION_FIT_SCENE
      ? action
      : d.ButtonAction[b];
  }
  return s;
}

void pqPhysCamNavigation::setDeviceSettings(const DeviceSettings& s)
{
  pqSettings* settings = pqApplicationCore::instance()->settings();
  const DeviceSettings d = defaultDeviceSettings();
  for (int a = 0; a < 6; ++a)
  {
    settings->setValue(AxisKey("DeadZone", a), Within(s.DeadZone[a], DeadZoneRange, d.DeadZone[a]));
    settings->setValue(
      AxisKey("Sensitivity", a), Within(s.Sensitivity[a], SensitivityRange, d.Sensitivity[a]));
  }
  settings->setValue(ExponentKey, Within(s.ResponseExponent, ExponentRange, d.ResponseExponent));
  for (int a = 0; a < 6; ++a)
  {
    settings->setValue(InvertKey(a), s.Inverted[a]);
    settings->setValue(AxisKey("On", a), s.Enabled[a]);
  }
  settings->setValue(DominantKey, s.DominantAxis);
  for (int b = 0; b < 2; ++b)
  {
    settings->setValue(ButtonKey(b), s.ButtonAction[b]);
  }
  this->keepSettings();
  this->applyDeviceSettings();
}

void pqPhysCamNavigation::keepSettings()
{
  // Written now, not when Qt gets round to it: a ParaView that is killed or
  // crashes right after a choice still keeps it.
  pqSettings* settings = pqApplicationCore::instance()->settings();
  settings->sync();
  if (settings->status() == QSettings::NoError || this->SettingsRefused)
  {
    return;
  }
  this->SettingsRefused = true; // told once
  const QString text =
    QString("the settings cannot be written to %1 (%2): the choices last only this session")
      .arg(settings->fileName(),
        settings->status() == QSettings::AccessError ? "not writable" : "not a settings file");
  this->report(text);
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    window->statusBar()->showMessage("PhysCam: " + text, 10000);
  }
}

void pqPhysCamNavigation::applyDeviceSettings()
{
  const DeviceSettings s = this->deviceSettings();
  if (this->Device)
  {
    for (int a = 0; a < 6; ++a)
    {
      this->Device->SetAxisDeadZone(a, s.DeadZone[a]);
      this->Device->SetSensitivity(a, s.Sensitivity[a]);
      this->Device->SetAxisInverted(a, s.Inverted[a]);
      this->Device->SetAxisEnabled(a, s.Enabled[a]);
    }
    this->Device->SetResponseExponent(s.ResponseExponent);
    this->Device->SetDominantAxis(s.DominantAxis);
  }
  // The actions that set the camera by themselves are ParaView's own reset
  // of the camera here (the plugin's model knows the client's renderer
  // only, which is empty when the server renders): the plugin takes them.
  for (int b = 0; b < 2; ++b)
  {
    this->ButtonResets[b] = ResetsTheCamera(s.ButtonAction[b]);
    this->Engine->SetButtonAction(
      b, this->ButtonResets[b] ? vtkInteractorStylePhysicalCamera::ACTION_NONE : s.ButtonAction[b]);
  }
  QString inverted, enabled, zones, sensitivities;
  for (int a = 0; a < 6; ++a)
  {
    inverted += QString(" %1").arg(s.Inverted[a] ? 1 : 0);
    enabled += QString(" %1").arg(s.Enabled[a] ? 1 : 0);
    zones += QString(" %1").arg(s.DeadZone[a], 0, 'g', QLocale::FloatingPointShortest);
    sensitivities += QString(" %1").arg(s.Sensitivity[a], 0, 'g', QLocale::FloatingPointShortest);
  }
  // The translations' and rotations' first (x, rx) as the group controls
  // show them, then every axis.
  this->report(QString("settings device dead-zone %1 sensitivity %2 %3 response %4 inverted%5 "
                       "dominant %6 buttons %7 %8 on%9 dead-zones%10 sensitivities%11")
                 .arg(s.DeadZone[0], 0, 'g', QLocale::FloatingPointShortest)
                 .arg(s.Sensitivity[0], 0, 'g', QLocale::FloatingPointShortest)
                 .arg(s.Sensitivity[3], 0, 'g', QLocale::FloatingPointShortest)
                 .arg(s.ResponseExponent, 0, 'g', QLocale::FloatingPointShortest)
                 .arg(inverted)
                 .arg(s.DominantAxis ? 1 : 0)
                 .arg(s.ButtonAction[0])
                 .arg(s.ButtonAction[1])
                 .arg(enabled, zones, sensitivities));
}

QString pqPhysCamNavigation::serialPort() const
{
  return pqApplicationCore::instance()->settings()->value("PhysCam/SerialPort").toString();
}

void pqPhysCamNavigation::setSerialPort(const QString& port)
{
  if (port == this->serialPort() && this->Device)
  {
    return;
  }
  pqApplicationCore::instance()->settings()->setValue("PhysCam/SerialPort", port);
  this->keepSettings();
  // The device in use let go (the camera coasts), then looked for anew.
  if (this->Device)
  {
    this->Engine->RemoveInputSource(this->Device);
    this->Device->RemoveAllObservers();
    this->Device->Close();
    this->Device = nullptr;
  }
  this->DeviceMessage.clear();
  this->openDevice();
  Q_EMIT this->deviceChanged(this->deviceName(), this->DeviceMessage);
}

QString pqPhysCamNavigation::deviceName() const
{
  return this->Device && this->Device->IsConnected()
    ? QString::fromUtf8(this->Device->GetDeviceName())
    : QString();
}

QStringList pqPhysCamNavigation::deviceIdentity() const
{
  const QString name = this->deviceName();
  if (name.isEmpty())
  {
    return {};
  }
  QStringList parts{ name };
  const int vendor = this->Device->GetVendorId();
  const int product = this->Device->GetProductId();
  if (vendor > 0 || product > 0)
  {
    parts << QString("%1:%2").arg(vendor, 4, 16, QChar('0')).arg(product, 4, 16, QChar('0'));
  }
  const QString serial = QString::fromUtf8(this->Device->GetSerialNumber());
  if (!serial.isEmpty())
  {
    parts << "serial " + serial;
  }
  return parts;
}

void pqPhysCamNavigation::openDevice()
{
  this->Device = vtkSmartPointer<vtkSpaceballDevice>::New();
  this->applyDeviceSettings();
  const QString port = this->serialPort();
  this->DeviceAsked = !port.isEmpty();
  if (this->DeviceAsked)
  {
    const QByteArray bytes = port.toLocal8Bit();
    this->Device->SetSerialPort(bytes.constData());
  }
  // The device's messages (found, unplugged, refused bytes) come as events;
  // its warnings about finding none are not errors of the application.
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(this);
  observer->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* data)
    {
      auto* self = static_cast<pqPhysCamNavigation*>(client);
      if (event == vtkPhysicalCameraInputSource::InputEvent)
      {
        // Its call data: when the input changed, on the steady clock.
        self->onDeviceInput(
          data ? *static_cast<const double*>(data) : std::numeric_limits<double>::quiet_NaN());
      }
      else
      {
        self->onDeviceEvent(event, static_cast<const char*>(data));
      }
    });
  for (unsigned long event : { static_cast<unsigned long>(vtkSpaceballDevice::DeviceConnectedEvent),
         static_cast<unsigned long>(vtkSpaceballDevice::DeviceDisconnectedEvent),
         static_cast<unsigned long>(vtkSpaceballDevice::DeviceMessageEvent),
         static_cast<unsigned long>(vtkPhysicalCameraInputSource::InputEvent),
         static_cast<unsigned long>(vtkCommand::WarningEvent),
         static_cast<unsigned long>(vtkCommand::ErrorEvent) })
  {
    this->Device->AddObserver(event, observer);
  }
  const QString before = this->DeviceMessage;
  const bool found = this->Device->Open();
  this->Engine->AddInputSource(this->Device);
  if (found && this->DeviceMessage == before) // unless Open told it itself
  {
    this->onDeviceEvent(vtkSpaceballDevice::DeviceConnectedEvent, nullptr);
  }
  else if (!port.isEmpty())
  {
    this->onDeviceEvent(vtkSpaceballDevice::DeviceMessageEvent, this->Device->GetLastError());
  }
  connect(&this->DeviceTimer, &QTimer::timeout, this, &pqPhysCamNavigation::pollDevice,
    Qt::UniqueConnection);
  this->armDeviceWake();
  this->DeviceTimer.start(RestingPollMs);
}

void pqPhysCamNavigation::armDeviceWake()
{
  // At rest the device's reader wakes the plugin as soon as the device
  // reports, is found or goes away (a call posted to this thread, which then
  // polls); while the camera moves, every frame polls.
  if (!this->Device || this->Moving)
  {
    return;
  }
  // (The model has no interactor here, so the device has none: it always
  // takes the wake.)
  this->Device->WakeOnNextReport(
    [this]()
    {
      QMetaObject::invokeMethod(
        this, [this]() { this->pollDevice(); }, Qt::QueuedConnection);
    });
}

void pqPhysCamNavigation::onDeviceInput(double steadySeconds)
{
  // Touched while at rest: the motion starts at the touch's own time (the
  // device's report, however late this poll came), and samples it (an input
  // that changed back to nothing moves nothing; a button pressed and let go
  // since the last step still counts at its time).
  const bool touched =
    this->Device->GetButtons() != 0 || this->deviceDeflected() || std::isfinite(steadySeconds);
  if (this->Enabled && !this->Moving && touched)
  {
    const double now = this->clockNow();
    const double at = steadySeconds - this->SteadyAtClockStart;
    this->startMoving(
      std::isfinite(at) && at <= now && at >= now - MaxWakeLagSeconds() ? at : -1.0);
  }
}

void pqPhysCamNavigation::onDeviceEvent(unsigned long event, const char* message)
{
  QString text;
  if (event == vtkSpaceballDevice::DeviceConnectedEvent)
  {
    text = "device " + QString::fromUtf8(this->Device->GetDeviceName());
  }
  else if (event == vtkSpaceballDevice::DeviceDisconnectedEvent)
  {
    text = "device unplugged; the camera coasts";
  }
  else if (event == vtkCommand::WarningEvent && !this->DeviceAsked)
  {
    return; // the search found none: most machines have no device
  }
  else
  {
    text = ErrorText(message);
  }
  if (text.isEmpty())
  {
    return;
  }
  this->DeviceMessage = text;
  this->report(text);
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    window->statusBar()->showMessage("PhysCam: " + text, 10000);
  }
  Q_EMIT this->deviceChanged(this->deviceName(), text);
}

namespace
{
// The data of a source's output port on the client: through a reduction to
// process 0 and ParaView's client-server mover (as pvpython's Fetch), or the
// pipeline's own output when the session is built in.
vtkSmartPointer<vtkDataObject> Fetch(pqOutputPort* port)
{
  vtkSMSourceProxy* source = port->getSourceProxy();
  vtkSMSessionProxyManager* proxies = source->GetSessionProxyManager();
  vtkSmartPointer<vtkSMSourceProxy> reducer;
  reducer.TakeReference(
    vtkSMSourceProxy::SafeDownCast(proxies->NewProxy("filters", "ReductionFilter")));
  vtkSmartPointer<vtkSMSourceProxy> mover;
  mover.TakeReference(
    vtkSMSourceProxy::SafeDownCast(proxies->NewProxy("filters", "ClientServerMoveData")));
  if (!reducer || !mover)
  {
    return nullptr;
  }
  vtkSMPropertyHelper(reducer, "Input").Set(source, port->getPortNumber());
  vtkSMPropertyHelper(reducer, "PassThrough").Set(0);
  reducer->UpdateVTKObjects();
  reducer->UpdatePipeline();
  vtkPVDataInformation* info = reducer->GetDataInformation(0);
  vtkSMPropertyHelper(mover, "Input").Set(reducer);
  vtkSMPropertyHelper(mover, "OutputDataType").Set(info->GetDataSetType());
  vtkSMPropertyHelper(mover, "WholeExtent").Set(info->GetExtent(), 6);
  mover->UpdateVTKObjects();
  mover->UpdatePipeline();
  auto* algorithm = vtkAlgorithm::SafeDownCast(mover->GetClientSideObject());
  vtkDataObject* data = algorithm ? algorithm->GetOutputDataObject(0) : nullptr;
  if (!data)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> copy;
  copy.TakeReference(data->NewInstance());
  copy->DeepCopy(data);
  return copy;
}
} // namespace

bool pqPhysCamNavigation::setViscosityField(pqOutputPort* port, const QString& array)
{
  if (!port)
  {
    this->Engine->SetViscosityField(nullptr, nullptr);
    this->FieldName.clear();
    this->report("field none");
    Q_EMIT this->fieldChanged(this->FieldName);
    return true;
  }
  const QString name = port->getSource()->getSMName() + " " + array;
  // The image comes to the client whole, through the reduction and the mover
  // (a copy each) and the copy kept here: refused before any of it when the
  // client cannot hold three copies and the model's float field beside them.
  vtkPVDataInformation* information = port->getDataInformation();
  const std::uint64_t kib = information
    ? static_cast<std::uint64_t>(std::max<vtkTypeInt64>(0, information->GetMemorySize()))
    : 0;
  const std::uint64_t points = information
    ? static_cast<std::uint64_t>(std::max<vtkIdType>(0, information->GetNumberOfPoints()))
    : 0;
  const std::string tooLarge = physcam::CheckMemory(3 * 1024 * kib + 4 * points,
    "the image of " + name.toStdString() + " (" + std::to_string(points) + " points)");
  if (!tooLarge.empty())
  {
    this->refuseField(name, QString::fromStdString(tooLarge) + "; the previous field is kept");
    return false;
  }
  vtkSmartPointer<vtkDataObject> data = Fetch(port);
  auto* image = vtkImageData::SafeDownCast(data);
  // The model's refusal (its error) is the reason told.
  QString why;
  vtkNew<vtkCallbackCommand> catcher;
  catcher->SetClientData(&why);
  catcher->SetCallback([](vtkObject*, unsigned long, void* client, void* message)
    { *static_cast<QString*>(client) = ErrorText(static_cast<const char*>(message)); });
  const unsigned long tag = this->Engine->AddObserver(vtkCommand::ErrorEvent, catcher);
  const QByteArray bytes = array.toUtf8();
  const bool set = image && this->Engine->SetViscosityField(image, bytes.constData());
  this->Engine->RemoveObserver(tag);
  if (!set)
  {
    if (why.isEmpty())
    {
      why = image ? "refused" : "the data of " + name + " did not come to the client as an image";
    }
    this->refuseField(name, why);
    return false;
  }
  this->FieldName = name;
  this->report("field " + name);
  Q_EMIT this->fieldChanged(this->FieldName);
  return true;
}

void pqPhysCamNavigation::refuseField(const QString& name, const QString& why)
{
  this->report("field refused " + name + ": " + why);
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    window->statusBar()->showMessage("PhysCam: the field " + name + " is refused: " + why, 10000);
  }
}

void pqPhysCamNavigation::pollDevice()
{
  // At rest only: while moving, every frame polls.
  if (this->Device && !this->Moving)
  {
    this->Device->Poll();
    this->armDeviceWake(); // unless the poll started a motion
  }
}

void pqPhysCamNavigation::resetCameraIfAsked()
{
  // A press of a button set to reset the camera, taken by a step of the
  // last Advance: ParaView's own reset (to the data's bounds, on the
  // server's data too). The next frame sees the camera moved by ParaView and
  // goes on from there.
  if (!this->ResetAsked)
  {
    return;
  }
  this->report(QString("device button %1 resets the camera").arg(this->ResetAsked));
  this->ResetAsked = 0;
  if (this->Enabled && this->View)
  {
    this->View->resetCamera();
    this->View->render();
  }
}

void pqPhysCamNavigation::shutdown()
{
  qApp->removeEventFilter(this);
  if (vtkInteractorStylePhysicalCamera::GetApplicationStyle() == this->Engine)
  {
    vtkInteractorStylePhysicalCamera::SetApplicationStyle(nullptr);
  }
  this->DeviceTimer.stop();
  if (this->Device)
  {
    this->Engine->RemoveInputSource(this->Device);
    this->Device->Close(); // its reader stopped: no wake comes after this
  }
  this->stopMoving();
  this->onViewChanged(nullptr);
  if (Instance == this)
  {
    Instance = nullptr;
  }
}

void pqPhysCamNavigation::setEnabled(bool on)
{
  if (on == this->Enabled)
  {
    return;
  }
  this->Enabled = on;
  if (!on)
  {
    this->stopMoving();
    this->dropHeldBackReleases();
    this->Engine->GetController()->ReleaseAllKeys();
    this->Engine->SetBrake(false);
    this->BrakeHeld = false;
  }
  pqApplicationCore::instance()->settings()->setValue("PhysCam/Enabled", on);
  this->keepSettings();
  this->report(QString("enabled %1").arg(on));
  Q_EMIT this->enabledChanged(on);
}

bool pqPhysCamNavigation::setPreset(const QString& name)
{
  const QByteArray bytes = name.toUtf8();
  if (!this->Engine->GetParameters()->ApplyPreset(bytes.constData()))
  {
    return false;
  }
  const bool changed = name != this->Preset;
  this->Preset = name;
  this->KeepBoundParameters = false; // a preset chosen: new data scales it again
  pqApplicationCore::instance()->settings()->setValue("PhysCam/Preset", name);
  this->keepSettings();
  if (changed)
  {
    this->report(QString("preset %1").arg(name));
    Q_EMIT this->presetChanged(name);
  }
  return true;
}

QStringList pqPhysCamNavigation::targetNames()
{
  return { "camera", "light", "representation", "orbit" };
}

bool pqPhysCamNavigation::setTarget(const QString& name)
{
  std::string why;
  if (!this->View && name != "camera")
  {
    why = "no render view";
  }
  else if (name == "camera")
  {
    why = this->Targets.SetTargetToCamera();
  }
  else if (name == "light")
  {
    why = this->Targets.SetTargetToLight();
  }
  else if (name == "orbit")
  {
    why = this->Targets.SetTargetToOrbit();
  }
  else if (name == "representation")
  {
    pqPipelineSource* source = pqActiveObjects::instance().activeSource();
    auto* representation =
      source ? qobject_cast<pqDataRepresentation*>(source->getRepresentation(this->View)) : nullptr;
    double bounds[6] = { 1, -1, 1, -1, 1, -1 };
    if (representation && representation->getInputDataInformation())
    {
      representation->getInputDataInformation()->GetBounds(bounds);
    }
    why = this->Targets.SetTargetToRepresentation(
      representation ? representation->getProxy() : nullptr, bounds);
  }
  else
  {
    why = "unknown target '" + name.toStdString() + "' (camera, light, representation, orbit)";
  }
  if (!why.empty())
  {
    const QString text = "target " + name + " refused: " + QString::fromStdString(why);
    this->report(text);
    if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
    {
      window->statusBar()->showMessage("PhysCam: " + text, 10000);
    }
  }
  this->report(QString::fromStdString(this->Targets.Describe()));
  Q_EMIT this->targetChanged(this->target());
  return why.empty();
}

void pqPhysCamNavigation::setBrake(bool on)
{
  this->BrakeButton = on;
  this->Engine->SetBrake(this->BrakeButton || this->BrakeHeld);
}

void pqPhysCamNavigation::onViewChanged(pqView* view)
{
  this->stopMoving();
  if (this->Recording && view != this->View)
  {
    // A flight is the view's: the recording ends there, as the track of the
    // view it was flown in.
    this->setRecording(false);
  }
  if (this->Widget)
  {
    this->Widget->removeEventFilter(this);
  }
  if (this->View)
  {
    disconnect(this->View, nullptr, this, nullptr);
  }
  this->View = qobject_cast<pqRenderView*>(view);
  this->Widget = this->View ? this->View->widget() : nullptr;
  if (!this->Widget)
  {
    return;
  }
  // The length follows what the view shows: its data updated, a
  // representation shown or hidden (then the preset's values scale with it,
  // before the user moves a slider or the camera).
  connect(this->View, &pqView::updateDataEvent, this, &pqPhysCamNavigation::fitToData);
  connect(this->View, &pqView::representationVisibilityChanged, this,
    [this](pqRepresentation*, bool) { this->fitToData(); });
  this->fitToData();
  // Its size and place, for the report (the keys: the application's filter).
  this->Widget->installEventFilter(this);
  this->Engine->SetDefaultRenderer(this->View->getRenderViewProxy()->GetRenderer());
  this->Targets.SetView(this->Engine->GetController(),
    this->View->getRenderViewProxy()->GetRenderer(), this->View->getRenderViewProxy());
  this->reportView();
}

void pqPhysCamNavigation::reportView()
{
  // Where the view is on the screen (for scripts that click into it).
  this->report(placeOf("view", this->Widget));
}

QString pqPhysCamNavigation::placeOf(const QString& name, QWidget* widget)
{
  if (!widget || !widget->isVisible())
  {
    return name + " hidden";
  }
  // The part of it that shows: clipped by its parents (a panel that
  // scrolls shows only some of its controls).
  QRect shown(widget->mapToGlobal(QPoint(0, 0)), widget->size());
  for (QWidget* parent = widget->parentWidget(); parent && !shown.isEmpty();
       parent = parent->parentWidget())
  {
    shown &= QRect(parent->mapToGlobal(QPoint(0, 0)), parent->size());
    if (parent->isWindow())
    {
      break;
    }
  }
  return placeOfBox(name, shown);
}

QString pqPhysCamNavigation::placeOfBox(const QString& name, const QRect& shown)
{
  if (shown.isEmpty())
  {
    return name + " hidden";
  }
  return QString("%1 %2 %3 %4 %5")
    .arg(name)
    .arg(shown.x())
    .arg(shown.y())
    .arg(shown.width())
    .arg(shown.height());
}

bool pqPhysCamNavigation::inView(QObject* watched) const
{
  bool inside = false;
  if (auto* widget = qobject_cast<QWidget*>(watched))
  {
    inside = this->Widget && (widget == this->Widget || this->Widget->isAncestorOf(widget));
  }
#if PARAVIEW_USING_QVTKOPENGLSTEREOWIDGET
  if (auto* stereo = qobject_cast<pqQVTKWidgetBase*>(this->Widget.data()))
  {
    inside = inside || (watched == stereo->embeddedOpenGLWindow());
  }
#endif
  return inside;
}

bool pqPhysCamNavigation::claimsShortcut(QObject* watched, const QKeyEvent* key) const
{
  // The keys the view takes for itself below: the bindings, the brake and
  // the presets' digits, unmodified, in the view.
  if ((key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) ||
    !this->inView(watched))
  {
    return false;
  }
  const int k = key->key();
  return BindingOf(k) >= 0 || IsCommand(k, physcam::KeyCommand::Brake) ||
    IsCommand(k, physcam::KeyCommand::Preset) || IsCommand(k, physcam::KeyCommand::Target);
}

bool pqPhysCamNavigation::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Widget && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
  {
    QTimer::singleShot(0, this,
      [this]()
      {
        if (this->Widget)
        {
          this->reportView();
        }
      });
  }
  if (this->Enabled && this->View && event->type() == QEvent::ShortcutOverride &&
    this->claimsShortcut(watched, static_cast<QKeyEvent*>(event)))
  {
    // ParaView's view frame binds S, D, F, G and B to its selection modes:
    // without this, Qt would give S, D and F to those shortcuts and never
    // to the view as keys. Accepted here, the key comes as a key press.
    event->accept();
    return true;
  }
  if (!this->Enabled || !this->View ||
    (event->type() != QEvent::KeyPress && event->type() != QEvent::KeyRelease))
  {
    return QObject::eventFilter(watched, event);
  }
  // The keys are watched for the whole application (this filter comes before
  // those ParaView installs, which hold back input while the pipeline
  // updates): the view's keys when they go to the view, and the release of a
  // held key wherever it goes (the focus may have moved on meanwhile).
  const bool inView = this->inView(watched);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool press = event->type() == QEvent::KeyPress;
  const int binding = BindingOf(key->key());
  // Shift pushes three times as hard while it is held, and a key pressed
  // with it keeps that push (as the library's style has it).
  this->ShiftHeld = (key->modifiers() & Qt::ShiftModifier) != 0;
  this->Engine->GetController()->SetShift(this->ShiftHeld);
  // A repeat Qt recognised is neither a press nor a release; a press after a
  // held-back release is looked at (it may be the repeat Qt missed).
  const bool repeat =
    key->isAutoRepeat() && !(press && binding >= 0 && this->HeldBack[binding].Active);
  if (!inView)
  {
    // A held key's release, or the press that may take a held-back release
    // back (the focus moved on while the key was held).
    if (press && !repeat && binding >= 0 && this->HeldBack[binding].Active)
    {
      this->bindingKey(binding, key->key(), key->nativeScanCode(), true, this->keyTime(key));
    }
    if (!press && !repeat)
    {
      if (binding >= 0 && this->Engine->GetController()->GetKeyHeld(binding))
      {
        this->bindingKey(binding, key->key(), key->nativeScanCode(), false, this->keyTime(key));
      }
      if (IsCommand(key->key(), physcam::KeyCommand::Brake) && this->BrakeHeld)
      {
        this->BrakeHeld = false;
        this->Engine->SetBrake(this->BrakeButton);
      }
    }
    return QObject::eventFilter(watched, event);
  }
  if (key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier))
  {
    return QObject::eventFilter(watched, event); // the application's shortcuts
  }
  if (binding >= 0)
  {
    if (!repeat)
    {
      this->bindingKey(binding, key->key(), key->nativeScanCode(), press, this->keyTime(key));
    }
    return true;
  }
  if (IsCommand(key->key(), physcam::KeyCommand::Brake))
  {
    if (!key->isAutoRepeat())
    {
      this->BrakeHeld = press;
      this->Engine->SetBrake(this->BrakeButton || this->BrakeHeld);
    }
    return true;
  }
  if (IsCommand(key->key(), physcam::KeyCommand::Target))
  {
    if (press && !key->isAutoRepeat())
    {
      // The next target that can be had, in the order of targetNames().
      const QStringList names = targetNames();
      const int at = names.indexOf(this->target());
      for (int k = 1; k <= names.size(); ++k)
      {
        if (this->setTarget(names[(at + k) % names.size()]))
        {
          break;
        }
      }
    }
    return true;
  }
  if (press && IsCommand(key->key(), physcam::KeyCommand::Preset) && !key->isAutoRepeat())
  {
    // 1 ... 9, then 0: the presets in their order.
    const int index = physcam::PresetOfKey(KeyName(key->key()));
    if (index < vtkPhysicalCameraParameters::GetNumberOfPresets())
    {
      this->setPreset(vtkPhysicalCameraParameters::GetPresetName(index));
      if (!this->Moving)
      {
        this->startMoving(); // the new preset's spring may move the camera
      }
    }
    return true;
  }
  return QObject::eventFilter(watched, event);
}

double pqPhysCamNavigation::keyTime(const QKeyEvent* key)
{
  const double now = this->clockNow();
  if (key->timestamp() == 0)
  {
    return now; // made by a program, not stamped
  }
  const double steadyNow = this->SteadyAtClockStart + now;
  const double steady =
    this->KeyStamps.ToSteady(static_cast<std::uint32_t>(key->timestamp()), steadyNow, steadyNow);
  return std::min(now, steady - this->SteadyAtClockStart);
}

void pqPhysCamNavigation::bindingKey(
  int binding, int qtKey, unsigned int keycode, bool press, double t)
{
  HeldBackRelease& back = this->HeldBack[binding];
  if (press)
  {
    if (back.Active)
    {
      // After a release held back: the repeat's press (its stamp, within
      // the timeline's autorepeat gap) takes the release back; a later one
      // is a new press after a real release.
      const double at = this->modelKey(binding, true, t);
      this->XKeys.Forget(back.Ticket);
      const bool repeated = at - back.Time <= physcam::KeyTimeline::AutorepeatGap;
      if (!repeated)
      {
        this->reportKey(back.QtKey, false, back.Time);
        this->reportKey(qtKey, true, at);
      }
      back = HeldBackRelease();
      return;
    }
    if (this->Engine->GetController()->GetKeyHeld(binding))
    {
      return; // held already
    }
    if (!this->Moving)
    {
      this->startMoving(t); // from the press: its whole push counts
    }
    this->reportKey(qtKey, true, this->modelKey(binding, true, t));
    return;
  }
  if (!this->Engine->GetController()->GetKeyHeld(binding))
  {
    return;
  }
  const double at = this->modelKey(binding, false, t);
  // On X the release may be a repeat's that Qt took for real: held back
  // until the server tells (its answer comes within a round trip).
  if (!this->XKeysTried && QGuiApplication::platformName() == QLatin1String("xcb"))
  {
    this->XKeysTried = true;
    std::string why;
    if (!this->XKeys.Open(nullptr, why))
    {
      this->report(
        QString("key releases taken as Qt tells them: %1").arg(QString::fromStdString(why)));
    }
  }
  const unsigned int ticket = this->XKeys.IsOpen() ? this->XKeys.Ask() : 0;
  if (ticket == 0 || !this->Moving)
  {
    this->reportKey(qtKey, false, at);
    return;
  }
  back.Active = true;
  back.QtKey = qtKey;
  back.Keycode = keycode;
  back.Time = at;
  back.Arrived = this->clockNow();
  back.Ticket = ticket;
  back.Down = false;
}

double pqPhysCamNavigation::settleReleases(double now)
{
  double until = now;
  for (HeldBackRelease& back : this->HeldBack)
  {
    if (!back.Active)
    {
      continue;
    }
    bool real = now - back.Arrived >= MaxReleaseWait; // no word, or no press, in time
    if (!back.Down && !real)
    {
      switch (this->XKeys.Poll(back.Ticket, back.Keycode))
      {
        case physcam::XKeyState::Down:
          back.Down = true; // a press is on its way
          break;
        case physcam::XKeyState::Waiting:
          break;
        default:
          real = true; // up, or no answer will come
      }
    }
    if (real)
    {
      this->XKeys.Forget(back.Ticket);
      this->reportKey(back.QtKey, false, back.Time);
      back = HeldBackRelease();
      continue;
    }
    until = std::min(until, back.Time);
  }
  return until;
}

void pqPhysCamNavigation::dropHeldBackReleases()
{
  for (HeldBackRelease& back : this->HeldBack)
  {
    if (back.Active)
    {
      this->XKeys.Forget(back.Ticket);
      this->reportKey(back.QtKey, false, back.Time);
      back = HeldBackRelease();
    }
  }
}

bool pqPhysCamNavigation::anyHeldBack() const
{
  return std::any_of(std::begin(this->HeldBack), std::end(this->HeldBack),
    [](const HeldBackRelease& back) { return back.Active; });
}

void pqPhysCamNavigation::fitToData()
{
  if (!this->View)
  {
    return;
  }
  // The bounds of what the view shows, from the data's information (the
  // client's renderer holds nothing when the server renders).
  double bounds[6];
  vtkMath::UninitializeBounds(bounds);
  for (pqRepresentation* r : this->View->getRepresentations())
  {
    auto* data = qobject_cast<pqDataRepresentation*>(r);
    if (!data || !data->isVisible() || !data->getInputDataInformation())
    {
      continue;
    }
    double b[6];
    data->getInputDataInformation()->GetBounds(b);
    if (!vtkMath::AreBoundsInitialized(b))
    {
      continue;
    }
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] =
        vtkMath::AreBoundsInitialized(bounds) ? std::min(bounds[2 * i], b[2 * i]) : b[2 * i];
      bounds[2 * i + 1] = vtkMath::AreBoundsInitialized(bounds)
        ? std::max(bounds[2 * i + 1], b[2 * i + 1])
        : b[2 * i + 1];
    }
  }
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return;
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  vtkPhysicalCameraParameters* parameters = this->Engine->GetParameters();
  // Only when the data changed: a parameter file loaded or a slider moved
  // since then keeps its values.
  if (diagonal > 0.0 && std::isfinite(diagonal) && diagonal != this->FittedDiagonal &&
    this->KeepBoundParameters)
  {
    // Parameters restored for the state loaded are kept as they were bound
    // (their own characteristic length), not scaled from the preset.
    this->FittedDiagonal = diagonal;
  }
  if (diagonal > 0.0 && std::isfinite(diagonal) && diagonal != this->FittedDiagonal)
  {
    this->FittedDiagonal = diagonal;
    parameters->SetCharacteristicLength(diagonal);
    // The preset's values scale with it.
    const QByteArray preset = this->Preset.toUtf8();
    parameters->ApplyPreset(preset.constData());
    this->report(QString("length %1").arg(diagonal, 0, 'g', 17));
    Q_EMIT this->parametersChanged();
  }
}

bool pqPhysCamNavigation::cameraMovedByOthers()
{
  vtkCamera* camera = this->View->getRenderViewProxy()->GetActiveCamera();
  return PoseOf(camera) != this->Written;
}

void pqPhysCamNavigation::restartFrom(double now)
{
  // From the pose the camera has now, at rest (ParaView or the user may have
  // moved it), the controller's clock started at now (its steps give the
  // keys and the device's reports by their own times on the steady clock).
  this->Engine->ResetState();
  this->Engine->Advance(0.0);
  vtkPhysicalCameraController* controller = this->Engine->GetController();
  controller->StopRealTime();
  controller->StartRealTime();
  controller->StartClockAt(this->SteadyAtClockStart + now);
  this->Written = PoseOf(this->View->getRenderViewProxy()->GetActiveCamera());
}

double pqPhysCamNavigation::modelKey(int binding, bool press, double t)
{
  // The controller's timed keys (the library's one key table), stamped on
  // the steady clock; the time it counts from, back on the navigation's clock.
  vtkPhysicalCameraController* controller = this->Engine->GetController();
  const double steady = this->SteadyAtClockStart + t;
  const double at = press ? controller->PressKey(binding, this->ShiftHeld, steady)
                          : controller->ReleaseKey(binding, steady);
  const double counted = controller->GetSteadyTimeOf(at);
  return std::isfinite(counted) ? counted - this->SteadyAtClockStart : t;
}

bool pqPhysCamNavigation::anyKeyHeld() const
{
  for (int b = 0; b < Bindings; ++b)
  {
    if (this->Engine->GetController()->GetKeyHeld(b))
    {
      return true;
    }
  }
  return false;
}

bool pqPhysCamNavigation::deviceDeflected() const
{
  double axes[6] = { 0, 0, 0, 0, 0, 0 };
  if (this->Device)
  {
    this->Device->GetAxes(axes);
  }
  return std::any_of(axes, axes + 6, [](double a) { return a != 0.0; });
}

void pqPhysCamNavigation::startMoving(double since)
{
  if (!this->View)
  {
    return;
  }
  this->fitToData();
  // The motion starts when its input came (a key's press: its whole push
  // counts), and the first frame steps up to now.
  const double now = since >= 0.0 ? since : this->clockNow();
  this->restartFrom(now);
  this->Moving = true;
  this->Frames = 0;
  this->MotionStart = now;
  this->report("moving " + this->poseText());
  this->View->getRenderViewProxy()->GetInteractor()->InvokeEvent(vtkCommand::StartInteractionEvent);
  this->Timer.start();
  Q_EMIT this->movingChanged(true);
}

void pqPhysCamNavigation::stopMoving()
{
  if (!this->Moving)
  {
    return;
  }
  this->Moving = false;
  this->Timer.stop();
  this->dropHeldBackReleases();
  this->Engine->GetController()->ReleaseAllKeys();
  this->Engine->GetController()->StopRealTime();
  if (this->View)
  {
    const double seconds = this->clockNow() - this->MotionStart;
    this->report("rest " + this->poseText() +
      QString(" steps %1 frames %2 seconds %3 ")
        .arg(this->Engine->GetStepCount())
        .arg(this->Frames)
        .arg(seconds, 0, 'f', 3) +
      QString::fromStdString(this->Targets.Describe()));
    vtkRenderWindowInteractor* interactor = this->View->getRenderViewProxy()->GetInteractor();
    // The full-quality frame of the pose at rest (ParaView draws it when the
    // interaction ends): told when drawn.
    disconnect(this->StillFrame);
    this->StillFrame = connect(this->View, &pqView::endRender, this,
      [this]()
      {
        disconnect(this->StillFrame);
        this->report("still frame");
      });
    interactor->InvokeEvent(vtkCommand::EndInteractionEvent);
    this->View->render();
  }
  this->armDeviceWake(); // at rest: the device's next report wakes the plugin
  Q_EMIT this->movingChanged(false);
}

void pqPhysCamNavigation::tick()
{
  if (!this->View)
  {
    this->stopMoving();
    return;
  }
  const double now = this->clockNow();
  if (this->cameraMovedByOthers())
  {
    // ParaView moved the camera (reset camera, a link, an animation, undo):
    // the motion stops there, and goes on from there if a key is held.
    const bool held = this->anyKeyHeld() || this->anyHeldBack();
    this->report("camera moved by ParaView " + this->poseText());
    this->restartFrom(now);
    if (!held)
    {
      this->stopMoving();
    }
    return;
  }
  // The time up to now (the controller steps it in fixed steps and keeps
  // the remainder), no further than a release that may yet be taken back.
  // A stall, as the library's style takes one: the steps catch up its first
  // 5 s with the input of those seconds (the keys' and the device's, each at
  // its own time), and the rest of it is dropped from the controller's
  // clock, its input with it.
  const double until = this->settleReleases(now);
  if (this->Device)
  {
    this->Device->Poll(); // its reports, for the steps to come
  }
  vtkPhysicalCameraController* controller = this->Engine->GetController();
  // (The controller stops short of a release the autorepeat gap takes back:
  // given until beyond it, it steps to until.)
  controller->AdvanceRealTimeTo(
    this->SteadyAtClockStart + until + physcam::KeyTimeline::AutorepeatGap);
  const double skipped = controller->GetLastSkippedSeconds();
  if (skipped > 0.0)
  {
    const double stepped = vtkPhysicalCameraController::GetMaximumCatchUpSeconds();
    this->report(QString("stall %1 s: its first %2 s stepped, %3 s skipped")
                   .arg(stepped + skipped, 0, 'f', 3)
                   .arg(stepped, 0, 'f', 3)
                   .arg(skipped, 0, 'f', 3));
  }
  this->Targets.Write(); // a light's or a representation's proxy takes the pose carried
  vtkSMRenderViewProxy* proxy = this->View->getRenderViewProxy();
  this->Written = PoseOf(proxy->GetActiveCamera());
  vtkRenderWindowInteractor* interactor = proxy->GetInteractor();
  interactor->InvokeEvent(vtkCommand::InteractionEvent);
  interactor->Render();
  ++this->Frames;
  if (this->Recording)
  {
    const double t = now - this->RecordingStart;
    const vtkIdType n = this->Recorded->GetNumberOfPoses();
    if (n >= vtkPhysCamCameraPath::GetMaximumNumberOfPoses())
    {
      // Full (hours of flight): the track is made of what was recorded.
      this->tell("the recording holds its most poses: it stops here", false);
      this->setRecording(false);
    }
    else if (n == 0 || t > this->Recorded->GetTime(n - 1))
    {
      this->Recorded->Record(t, proxy->GetActiveCamera());
    }
  }
  this->resetCameraIfAsked();

  // At rest: no key held or pushing still (the controller's input), no
  // release held back, the device not deflected, every body still.
  if (!this->anyHeldBack() && !this->deviceDeflected() && this->Engine->IsAtRest())
  {
    this->stopMoving();
  }
}

void pqPhysCamNavigation::tell(const QString& text, bool error)
{
  this->report(text);
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    window->statusBar()->showMessage("PhysCam: " + text, error ? 20000 : 10000);
  }
}

void pqPhysCamNavigation::setRecording(bool on)
{
  if (on == this->Recording)
  {
    return;
  }
  if (on)
  {
    if (!this->View)
    {
      this->tell("no flight recorded: there is no render view", true);
      Q_EMIT this->recordingChanged(false);
      return;
    }
    this->Recorded->Initialize();
    this->Recording = true;
    this->RecordingStart = this->clockNow();
    this->Recorded->Record(0.0, this->View->getRenderViewProxy()->GetActiveCamera());
    this->report("recording the flight");
    Q_EMIT this->recordingChanged(true);
    return;
  }
  this->Recording = false;
  Q_EMIT this->recordingChanged(false);
  this->trackFrom(this->Recorded, "the flight");
}

bool pqPhysCamNavigation::loadCameraPath(const QString& fileName)
{
  vtkNew<vtkPhysCamCameraPath> path;
  vtkNew<vtkCallbackCommand> quiet; // the refusal is told below
  path->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (!path->ReadFile(fileName.toStdString().c_str()))
  {
    this->tell(QString("no camera track: %1").arg(path->GetLastError()), true);
    return false;
  }
  return this->trackFrom(path, QFileInfo(fileName).fileName());
}

bool pqPhysCamNavigation::trackFrom(vtkPhysCamCameraPath* path, const QString& what)
{
  int keyframes = 0;
  int frames = 0;
  const vtkIdType poses = path->GetNumberOfPoses();
  const std::string refused = this->View
    ? physcam::MakeCameraTrack(this->View->getProxy(), path, keyframes, frames)
    : std::string("there is no render view");
  if (!refused.empty())
  {
    this->tell(QString("no camera track: %1").arg(refused.c_str()), true);
    return false;
  }
  this->tell(QString("camera track: %1 keyframes of the %2 poses of %3 over %4 s, in the "
                     "Animation View (%5 frames at %6 a second)")
               .arg(keyframes)
               .arg(poses)
               .arg(what)
               .arg(path->GetDuration(), 0, 'f', 2)
               .arg(frames)
               .arg(physcam::CameraTrackFramesPerSecond),
    false);
  // The first and last keyframes as ParaView holds them, and the poses
  // they came from: for the report's readers to compare.
  for (int k : { 0, keyframes - 1 })
  {
    double t = 0.0, pose[9];
    if (physcam::CameraTrackKeyframe(this->View->getProxy(), k, t, pose))
    {
      const vtkIdType i =
        path->GetThinnedIndex(vtkPhysCamCameraPath::GetMaximumNumberOfTrackKeyframes(), k);
      double flown[9];
      path->GetPosition(i, flown);
      path->GetFocalPoint(i, flown + 3);
      path->GetViewUp(i, flown + 6);
      QString line = QString("track keyframe %1 time %2 flown %3")
                       .arg(k)
                       .arg(t, 0, 'g', 17)
                       .arg(path->GetTime(i), 0, 'g', 17);
      for (int which = 0; which < 2; ++which)
      {
        line += which == 0 ? " key" : " pose";
        for (int c = 0; c < 9; ++c)
        {
          line += QString(" %1").arg((which == 0 ? pose : flown)[c], 0, 'g', 17);
        }
      }
      this->report(line);
    }
  }
  return true;
}

QString pqPhysCamNavigation::poseText() const
{
  vtkCamera* camera = this->View->getRenderViewProxy()->GetActiveCamera();
  const double* p = camera->GetPosition();
  const double* f = camera->GetFocalPoint();
  const double* u = camera->GetViewUp();
  QString text = "position";
  for (int i = 0; i < 3; ++i)
  {
    text += QString(" %1").arg(p[i], 0, 'g', 17);
  }
  text += " focal";
  for (int i = 0; i < 3; ++i)
  {
    text += QString(" %1").arg(f[i], 0, 'g', 17);
  }
  text += " up";
  for (int i = 0; i < 3; ++i)
  {
    text += QString(" %1").arg(u[i], 0, 'g', 17);
  }
  return text +
    QString(" length %1 preset %2")
      .arg(this->Engine->GetParameters()->GetCharacteristicLength(), 0, 'g', 17)
      .arg(this->Preset);
}

void pqPhysCamNavigation::reportKey(int key, bool press, double t)
{
  // When the model took the key, on its clock (the motion's steps count from
  // the press): what a script compares with the library's model for the same
  // hold, whatever delays the key had on its way here.
  this->report(QString("key %1 %2 %3")
                 .arg(QKeySequence(key).toString(), press ? "press" : "release")
                 .arg(t, 0, 'f', 6));
}

void pqPhysCamNavigation::report(const QString& line)
{
  if (this->ReportFile.isEmpty())
  {
    return;
  }
  // Appended to a regular file only: opened without blocking (a FIFO that
  // nobody reads would otherwise hang ParaView here), and refused once, with
  // why, if it is anything else or cannot be written.
  const QByteArray path = QFile::encodeName(this->ReportFile);
  const int fd = ::open(
    path.constData(), O_WRONLY | O_APPEND | O_CREAT | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  std::string why;
  struct stat status;
  if (fd < 0)
  {
    why = std::strerror(errno);
  }
  else if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))
  {
    why = "it is not a regular file";
  }
  else
  {
    // One report line for one call: a line break inside it would read as
    // lines of their own.
    QString one = line;
    one.replace(QLatin1Char('\n'), QLatin1Char(' ')).replace(QLatin1Char('\r'), QLatin1Char(' '));
    const QByteArray bytes = (one + "\n").toUtf8();
    qint64 written = 0;
    while (written < bytes.size())
    {
      const ssize_t n =
        ::write(fd, bytes.constData() + written, static_cast<size_t>(bytes.size() - written));
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        why = std::string("writing to it failed: ") +
          (n < 0 ? std::strerror(errno) : "nothing written");
        break;
      }
      written += n;
    }
  }
  if (fd >= 0)
  {
    ::close(fd);
  }
  if (!why.empty())
  {
    qWarning("PhysCam: the report file %s (PHYSCAM_PARAVIEW_REPORT) is refused: %s; nothing more "
             "is reported",
      path.constData(), why.c_str());
    this->ReportFile.clear();
  }
}
