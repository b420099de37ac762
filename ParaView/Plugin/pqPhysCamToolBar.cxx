// SPDX-License-Identifier: BSD-3-Clause
#include "pqPhysCamToolBar.h"

#include "pqPhysCamNavigation.h"
#include "vtkPhysicalCameraParameters.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QLabel>
#include <QMainWindow>
#include <QSignalBlocker>
#include <QTimer>

pqPhysCamToolBar::pqPhysCamToolBar(QWidget* parent)
  : QToolBar("Physical Camera", parent)
{
  this->setObjectName("PhysCamToolBar");
  this->Enable = this->addAction("PhysCam");
  this->Enable->setObjectName("PhysCamEnable");
  this->Enable->setCheckable(true);
  this->Enable->setToolTip("The physical camera in the active render view: W/S, A/D, R/F push, "
                           "the arrows and Q/E turn, Space brakes, 1 ... 0 choose the preset");
  this->Presets = new QComboBox(this);
  this->Presets->setObjectName("PhysCamPresets");
  this->Presets->setToolTip("The physical camera's preset (the keys 1 ... 9 and 0)");
  for (int i = 0; i < vtkPhysicalCameraParameters::GetNumberOfPresets(); ++i)
  {
    this->Presets->addItem(vtkPhysicalCameraParameters::GetPresetName(i));
  }
  this->addWidget(this->Presets);
  this->Brake = this->addAction("Brake");
  this->Brake->setObjectName("PhysCamBrake");
  this->Brake->setCheckable(true);
  this->Brake->setToolTip("Holds the camera still (as Space held in the view)");
  this->Device = new QLabel("no device", this);
  this->Device->setObjectName("PhysCamDevice");
  this->Device->setToolTip("The 6-DOF device the physical camera reads (a SpaceMouse, "
                           "spacenavd, or the serial port of the setting PhysCam/SerialPort)");
  this->addWidget(this->Device);
  // The toolbar may come before the navigation has started: joined once the
  // event loop runs.
  QTimer::singleShot(0, this, &pqPhysCamToolBar::connectToNavigation);
}

pqPhysCamToolBar::~pqPhysCamToolBar() = default;

void pqPhysCamToolBar::connectToNavigation()
{
  // A row of its own: at the end of a full row its controls would be folded
  // away behind the row's extension button.
  if (auto* window = qobject_cast<QMainWindow*>(this->parentWidget()))
  {
    if (window->toolBarArea(this) == Qt::TopToolBarArea)
    {
      window->insertToolBarBreak(this);
    }
  }
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    this->setEnabled(false);
    return;
  }
  {
    const QSignalBlocker a(this->Enable);
    const QSignalBlocker b(this->Presets);
    this->Enable->setChecked(navigation->isEnabled());
    this->Presets->setCurrentText(navigation->preset());
  }
  for (QWidget* w : { this->widgetForAction(this->Enable), this->widgetForAction(this->Brake),
         static_cast<QWidget*>(this->Presets), static_cast<QWidget*>(this) })
  {
    if (w)
    {
      w->installEventFilter(this);
    }
  }
  this->reportPlaces();
  connect(this->Enable, &QAction::toggled, navigation, &pqPhysCamNavigation::setEnabled);
  connect(this->Brake, &QAction::toggled, navigation, &pqPhysCamNavigation::setBrake);
  connect(this->Presets, &QComboBox::currentTextChanged, navigation,
    [navigation](const QString& name) { navigation->setPreset(name); });
  connect(navigation, &pqPhysCamNavigation::enabledChanged, this,
    [this](bool on)
    {
      const QSignalBlocker block(this->Enable);
      this->Enable->setChecked(on);
    });
  const auto showDevice = [this](const QString& name, const QString& message)
  {
    this->Device->setText(name.isEmpty() ? "no device" : name);
    this->Device->setToolTip(message);
  };
  showDevice(navigation->deviceName(), navigation->deviceMessage());
  connect(navigation, &pqPhysCamNavigation::deviceChanged, this, showDevice);
  connect(navigation, &pqPhysCamNavigation::presetChanged, this,
    [this](const QString& name)
    {
      const QSignalBlocker block(this->Presets);
      this->Presets->setCurrentText(name);
    });
}

bool pqPhysCamToolBar::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::Move || event->type() == QEvent::Resize ||
    event->type() == QEvent::Show)
  {
    QTimer::singleShot(0, this, &pqPhysCamToolBar::reportPlaces);
  }
  return QToolBar::eventFilter(watched, event);
}

void pqPhysCamToolBar::reportPlaces()
{
  // Where the toolbar's controls are on the screen (for scripts that click).
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    return;
  }
  const auto place = [](const char* name, QWidget* w)
  {
    if (!w || !w->isVisible())
    {
      return QString("%1 hidden").arg(name);
    }
    const QPoint corner = w->mapToGlobal(QPoint(0, 0));
    return QString("%1 %2 %3 %4 %5").arg(name).arg(corner.x()).arg(corner.y()).arg(w->width()).arg(w->height());
  };
  navigation->report("toolbar " + place("enable", this->widgetForAction(this->Enable)) + " " +
    place("presets", this->Presets) + " " + place("brake", this->widgetForAction(this->Brake)));
}
