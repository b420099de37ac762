// SPDX-License-Identifier: BSD-3-Clause
#include "pqPhysCamToolBar.h"

#include "pqPhysCamNavigation.h"
#include "vtkPhysicalCameraParameters.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QStringList>
#include <QToolButton>

#include <pqApplicationCore.h>
#include <pqOutputPort.h>
#include <pqPipelineSource.h>
#include <pqServerManagerModel.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <QSignalBlocker>
#include <QPointer>
#include <QTimer>

#include <string>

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
  this->Targets = new QComboBox(this);
  this->Targets->setObjectName("PhysCamTarget");
  this->Targets->setToolTip("What the physical camera moves (the key T walks them): the camera, "
                            "the view's first Light Inspector light in scene coordinates (or the "
                            "light kit's key light), the active source's representation, or the "
                            "view about its center of rotation");
  this->Targets->addItems(pqPhysCamNavigation::targetNames());
  this->addWidget(this->Targets);
  this->Brake = this->addAction("Brake");
  this->Brake->setObjectName("PhysCamBrake");
  this->Brake->setCheckable(true);
  this->Brake->setToolTip("Holds the camera still (as Space held in the view)");
  this->Record = this->addAction("Record");
  this->Record->setObjectName("PhysCamRecord");
  this->Record->setCheckable(true);
  this->Record->setToolTip("Records the flight; pressed again, the flight becomes the view's "
                           "camera track in the Animation View (keyframes at the flight's own "
                           "times, to play, edit and save with Save Animation)");
  this->LoadPath = this->addAction("Load Path");
  this->LoadPath->setObjectName("PhysCamLoadPath");
  this->LoadPath->setToolTip("A camera path (the walkthrough's camera-path.vtp or .txt) as the "
                             "view's camera track in the Animation View");
  this->Field = new QToolButton(this);
  this->Field->setObjectName("PhysCamField");
  this->Field->setText("no field");
  this->Field->setToolTip("The viscosity field: a point array of a 3D image of the pipeline");
  this->Field->setPopupMode(QToolButton::InstantPopup);
  this->FieldMenu = new QMenu(this->Field);
  this->FieldMenu->setObjectName("PhysCamFieldMenu");
  this->Field->setMenu(this->FieldMenu);
  connect(this->FieldMenu, &QMenu::aboutToShow, this, &pqPhysCamToolBar::fillFieldMenu);
  this->addWidget(this->Field);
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
         this->widgetForAction(this->Record), this->widgetForAction(this->LoadPath),
         static_cast<QWidget*>(this->Presets), static_cast<QWidget*>(this->Targets),
         static_cast<QWidget*>(this->Field),
         static_cast<QWidget*>(this) })
  {
    if (w)
    {
      w->installEventFilter(this);
    }
  }
  this->reportPlaces();
  connect(this->Enable, &QAction::toggled, navigation, &pqPhysCamNavigation::setEnabled);
  connect(this->Brake, &QAction::toggled, navigation, &pqPhysCamNavigation::setBrake);
  connect(this->Record, &QAction::toggled, navigation, &pqPhysCamNavigation::setRecording);
  connect(this->LoadPath, &QAction::triggered, navigation,
    [this, navigation]()
    {
      const QString name = QFileDialog::getOpenFileName(this,
        "Load a camera path into the Animation View", QString(),
        "Camera paths (*.vtp *.txt);;All files (*)");
      if (!name.isEmpty())
      {
        navigation->loadCameraPath(name);
      }
    });
  connect(navigation, &pqPhysCamNavigation::recordingChanged, this,
    [this](bool on)
    {
      const QSignalBlocker blocked(this->Record);
      this->Record->setChecked(on);
    });
  connect(this->Presets, &QComboBox::currentTextChanged, navigation,
    [navigation](const QString& name) { navigation->setPreset(name); });
  // A target refused is told by the navigation, which is back on the camera.
  connect(this->Targets, &QComboBox::currentTextChanged, navigation,
    [navigation](const QString& name) { navigation->setTarget(name); });
  connect(navigation, &pqPhysCamNavigation::targetChanged, this,
    [this](const QString& name)
    {
      const QSignalBlocker block(this->Targets);
      this->Targets->setCurrentText(name);
    });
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
  connect(navigation, &pqPhysCamNavigation::fieldChanged, this,
    [this](const QString& name) { this->Field->setText(name.isEmpty() ? "no field" : name); });
  connect(navigation, &pqPhysCamNavigation::presetChanged, this,
    [this](const QString& name)
    {
      const QSignalBlocker block(this->Presets);
      this->Presets->setCurrentText(name);
    });
}

void pqPhysCamToolBar::fillFieldMenu()
{
  // What the pipeline has now: every one-component point array of every
  // output that is a three-dimensional image.
  this->FieldMenu->clear();
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    return;
  }
  QStringList names;
  this->FieldMenu->addAction("no field", this, [navigation]() { navigation->setViscosityField(nullptr, QString()); });
  names << "no field";
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    for (pqOutputPort* port : source->getOutputPorts())
    {
      vtkPVDataInformation* info = port->getDataInformation();
      if (!info || !info->GetDataClassName() ||
        std::string(info->GetDataClassName()) != "vtkImageData")
      {
        continue;
      }
      const int* e = info->GetExtent();
      if (!(e[1] > e[0] && e[3] > e[2] && e[5] > e[4]))
      {
        continue; // not three-dimensional
      }
      vtkPVDataSetAttributesInformation* arrays = info->GetPointDataInformation();
      for (int a = 0; arrays && a < arrays->GetNumberOfArrays(); ++a)
      {
        vtkPVArrayInformation* array = arrays->GetArrayInformation(a);
        if (!array || !array->GetName() || array->GetNumberOfComponents() != 1)
        {
          continue;
        }
        const QString arrayName = QString::fromUtf8(array->GetName());
        const QString label = source->getSMName() + " " + arrayName;
        QPointer<pqOutputPort> guarded(port);
        this->FieldMenu->addAction(label, this,
          [navigation, guarded, arrayName]()
          {
            if (guarded)
            {
              navigation->setViscosityField(guarded, arrayName);
            }
          });
        names << label;
      }
    }
  }
  navigation->report("field menu " + names.join(" | "));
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
  const auto place = &pqPhysCamNavigation::placeOf;
  navigation->report("toolbar " + place("enable", this->widgetForAction(this->Enable)) + " " +
    place("presets", this->Presets) + " " + place("target", this->Targets) + " " +
    place("brake", this->widgetForAction(this->Brake)) + " " + place("field", this->Field) + " " +
    place("record", this->widgetForAction(this->Record)) + " " +
    place("loadpath", this->widgetForAction(this->LoadPath)));
  // And ParaView's own controls that move the camera (a script that plays an
  // animation or resets the camera clicks them): the buttons of its actions,
  // by their names, in whichever of its toolbars holds them.
  QWidget* window = this->window();
  QStringList controls;
  for (const char* name : { "actionVCRPlay", "actionResetCamera", "actionVCRLastFrame",
         "actionVCRFirstFrame" })
  {
    QWidget* button = nullptr;
    for (QAction* action : window->findChildren<QAction*>(QLatin1String(name)))
    {
      for (QToolBar* bar : window->findChildren<QToolBar*>())
      {
        if (!button && bar->isVisible() && bar->widgetForAction(action))
        {
          button = bar->widgetForAction(action);
        }
      }
    }
    controls << place(name, button);
  }
  navigation->report("paraview controls " + controls.join(" "));
}
