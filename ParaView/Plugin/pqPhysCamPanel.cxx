// SPDX-License-Identifier: BSD-3-Clause
#include "pqPhysCamPanel.h"

#include "PhysCamInputPipeline.h"
#include "pqPhysCamNavigation.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"

#include <algorithm>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFontMetrics>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSizePolicy>
#include <QSlider>
#include <QStringList>
#include <QTabBar>
#include <QTabWidget>
#include <QVBoxLayout>

namespace
{
constexpr int Steps = 1000; // a slider's positions
// The device's ranges: the input pipeline's.
using Pipeline = physcam::devices::PipelineSettings;

vtkPhysicalCameraParameters* ParametersOf(pqPhysCamNavigation* navigation)
{
  return navigation ? navigation->model()->GetParameters() : nullptr;
}
} // namespace

pqPhysCamPanel::pqPhysCamPanel(QWidget* parent)
  : QDockWidget("Physical Camera", parent)
{
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  // The regimes: static blue, dynamic orange, locked grey; and the contact.
  auto* regimes = new QHBoxLayout();
  const char* names[6] = { "x", "y", "z", "rx", "ry", "rz" };
  for (int a = 0; a < 6; ++a)
  {
    this->Regimes[a] = new QLabel(names[a], body);
    this->Regimes[a]->setObjectName(QString("PhysCamRegime%1").arg(a));
    this->Regimes[a]->setAlignment(Qt::AlignCenter);
    this->Regimes[a]->setMinimumWidth(28);
    regimes->addWidget(this->Regimes[a]);
  }
  this->Contact = new QLabel("contact", body);
  regimes->addWidget(this->Contact);
  regimes->addStretch();
  layout->addLayout(regimes);
  auto* grid = new QGridLayout();
  // The valuators: the first page (the model's feel) here, the others on a
  // page of their own (the thresholds' speeds, dampings, input scale, brake,
  // body, and the locks and keeps as switches).
  auto* more = new QWidget(this);
  auto* moreGrid = new QGridLayout(more);
  for (int k = 0; k < physcam::sliders::Count; ++k)
  {
    const bool first = k < physcam::sliders::PageSize;
    QWidget* owner = first ? body : more;
    QGridLayout* into = first ? grid : moreGrid;
    const int at = first ? k : k - physcam::sliders::PageSize;
    Row row;
    row.Title = new QLabel(owner);
    row.Slider = new QSlider(Qt::Horizontal, owner);
    row.Slider->setObjectName(QString("PhysCamSlider%1").arg(k));
    row.Slider->setRange(0, Steps);
    into->addWidget(row.Title, 2 * at, 0);
    into->addWidget(row.Slider, 2 * at + 1, 0);
    connect(row.Slider, &QSlider::valueChanged, this, [this, k](int v) { this->moved(k, v); });
    // Released: centred again on the value reached (the scale follows).
    connect(row.Slider, &QSlider::sliderReleased, this, [this]() { this->showParameters(); });
    this->Rows.push_back(row);
  }
  layout->addLayout(grid);
  auto* files = new QHBoxLayout();
  auto* saveButton = new QPushButton("Save...", body);
  auto* loadButton = new QPushButton("Load...", body);
  saveButton->setObjectName("PhysCamSave");
  loadButton->setObjectName("PhysCamLoad");
  this->SaveButton = saveButton;
  this->LoadButton = loadButton;
  auto* bindButton = new QPushButton("Bind to state", body);
  bindButton->setObjectName("PhysCamBind");
  bindButton->setToolTip("Keep these parameters for the state file loaded or saved last: loading "
                         "that state restores them");
  this->BindButton = bindButton;
  files->addWidget(saveButton);
  files->addWidget(loadButton);
  files->addWidget(bindButton);
  files->addStretch();
  layout->addLayout(files);
  // The last message, in a place of its own height: a longer one never moves
  // the controls around it (it is shortened in its middle to fit, and whole
  // in its tooltip), nor widens the panel.
  this->Message = new QLabel(body);
  this->Message->setObjectName("PhysCamMessage");
  this->Message->setWordWrap(true);
  this->Message->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  this->Message->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  this->Message->setFixedHeight(
    MessageLines * this->Message->fontMetrics().lineSpacing() + 2 * this->Message->margin() + 2);
  this->Message->installEventFilter(this);
  layout->addWidget(this->Message);
  layout->addStretch();
  QWidget* device = this->makeDevicePage();
  // As wide as the sliders need, whatever the message says (a long one
  // wraps): the controls stay where they are.
  body->setFixedWidth(300);
  device->setFixedWidth(300);
  more->setFixedWidth(300);
  moreGrid->setRowStretch(2 * (physcam::sliders::Count - physcam::sliders::PageSize), 1);
  // Two pages: the camera's parameters, the device's settings. On a screen
  // too short for a page, it scrolls.
  this->Pages = new QTabWidget(this);
  this->Pages->setObjectName("PhysCamPages");
  for (QWidget* page : { body, device, more })
  {
    auto* scroll = new QScrollArea(this->Pages);
    scroll->setWidget(page);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(300 + scroll->verticalScrollBar()->sizeHint().width());
    connect(scroll->verticalScrollBar(), &QScrollBar::valueChanged, this,
      [this](int) { QTimer::singleShot(0, this, &pqPhysCamPanel::reportPlaces); });
    this->Pages->addTab(scroll, page == body ? "Camera" : page == device ? "Device" : "More");
  }
  connect(this->Pages, &QTabWidget::currentChanged, this,
    [this](int) { QTimer::singleShot(0, this, &pqPhysCamPanel::reportPlaces); });
  this->setWidget(this->Pages);
  connect(saveButton, &QPushButton::clicked, this,
    [this]()
    {
      const QString name = QFileDialog::getSaveFileName(
        this, "Save the physical camera's parameters", QString(), "PhysCam parameters (*.json)");
      if (!name.isEmpty())
      {
        this->save(name);
      }
    });
  connect(loadButton, &QPushButton::clicked, this,
    [this]()
    {
      const QString name =
        QFileDialog::getOpenFileName(this, "Load the physical camera's parameters", QString(),
          "PhysCam parameters (*.json);;All files (*)");
      if (!name.isEmpty())
      {
        this->load(name);
      }
    });
  connect(bindButton, &QPushButton::clicked, this,
    [this]()
    {
      if (pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance())
      {
        navigation->bindToStateFile();
      }
    });
  this->connectDeviceControls();
  this->Refresh.setInterval(100);
  connect(&this->Refresh, &QTimer::timeout, this, &pqPhysCamPanel::showRegimes);
  QTimer::singleShot(0, this, &pqPhysCamPanel::connectToNavigation);
}

pqPhysCamPanel::~pqPhysCamPanel() = default;

QWidget* pqPhysCamPanel::makeDevicePage()
{
  // The 6-DOF device: where it is, and its input pipeline, one setting a
  // row (its name, then its control).
  auto* device = new QWidget(this);
  auto* form = new QGridLayout(device);
  form->setColumnStretch(1, 1);
  int line = 0;
  const auto row = [&](const char* name, QWidget* control)
  {
    form->addWidget(new QLabel(name, device), line, 0);
    form->addWidget(control, line++, 1);
  };
  // The device connected, as it says of itself: its model, ids and serial
  // number, a line each (a long one shortened, whole in its tooltip).
  this->DeviceShown = new QLabel(NoDeviceText, device);
  this->DeviceShown->setObjectName("PhysCamDeviceShown");
  this->DeviceShown->setTextFormat(Qt::PlainText); // a device's name is never markup
  this->DeviceShown->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  this->DeviceShown->setFixedHeight(3 * this->DeviceShown->fontMetrics().lineSpacing() + 2);
  this->DeviceShown->setTextInteractionFlags(Qt::TextSelectableByMouse);
  row("Device", this->DeviceShown);
  this->Port = new QLineEdit(device);
  this->Port->setPlaceholderText("search for one");
  this->Port->setToolTip("The serial port of a Spaceball or Magellan (for example /dev/ttyUSB0); "
                         "empty: the first USB or Bluetooth device, then spacenavd");
  row("Serial port", this->Port);
  const auto spin = [device](double low, double high, double step, int decimals, const char* tip)
  {
    auto* box = new QDoubleSpinBox(device);
    box->setRange(low, high);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false); // a typed value counts once entered
    box->setToolTip(tip);
    return box;
  };
  this->DeadZone = spin(0.0, Pipeline::MaxDeadZone, 0.01, 3,
    "A deflection below this share of the full scale reads as none");
  row("Dead zone", this->DeadZone);
  this->Sensitivity[0] =
    spin(0.0, Pipeline::MaxSensitivity, 0.1, 2, "The sensitivity of the three translation axes");
  row("Move", this->Sensitivity[0]);
  this->Sensitivity[1] =
    spin(0.0, Pipeline::MaxSensitivity, 0.1, 2, "The sensitivity of the three rotation axes");
  row("Turn", this->Sensitivity[1]);
  this->Response = spin(
    Pipeline::MinExponent, Pipeline::MaxExponent, 0.1, 2, "1: linear, higher: finer near rest");
  row("Response", this->Response);
  const char* axes[6] = { "x", "y", "z", "rx", "ry", "rz" };
  for (int half = 0; half < 2; ++half)
  {
    auto* boxes = new QHBoxLayout();
    for (int a = 3 * half; a < 3 * half + 3; ++a)
    {
      this->Inverted[a] = new QCheckBox(axes[a], device);
      boxes->addWidget(this->Inverted[a]);
    }
    boxes->addStretch();
    if (half == 0)
    {
      form->addWidget(new QLabel("Invert", device), line, 0);
    }
    form->addLayout(boxes, line++, 1);
  }
  // Each axis on its own: on, dead zone, sensitivity (the rows above set
  // all axes, or the translations' and the rotations', at once).
  {
    auto* axisGrid = new QGridLayout();
    const char* headings[3] = { "on", "dead zone", "sensitivity" };
    for (int c = 0; c < 3; ++c)
    {
      axisGrid->addWidget(new QLabel(headings[c], device), 0, c);
    }
    for (int a = 0; a < 6; ++a)
    {
      // Named by its axis: a click on the name toggles it too.
      this->Enabled[a] = new QCheckBox(axes[a], device);
      this->Enabled[a]->setToolTip(QString("Axis %1 moves the camera").arg(axes[a]));
      // As wide as its box and name: a click on its middle is a click on them.
      axisGrid->addWidget(this->Enabled[a], a + 1, 0, Qt::AlignLeft);
      this->AxisDeadZone[a] = spin(0.0, Pipeline::MaxDeadZone, 0.01, 3,
        "This axis's dead zone: a deflection below this share of the full scale reads as none");
      axisGrid->addWidget(this->AxisDeadZone[a], a + 1, 1);
      this->AxisSensitivity[a] =
        spin(0.0, Pipeline::MaxSensitivity, 0.1, 2, "This axis's sensitivity");
      axisGrid->addWidget(this->AxisSensitivity[a], a + 1, 2);
    }
    form->addLayout(axisGrid, line++, 0, 1, 2);
  }
  this->Dominant = new QCheckBox("Dominant axis only", device);
  this->Dominant->setToolTip("Only the axis pushed the most moves the camera");
  form->addWidget(this->Dominant, line++, 0, 1, 2);
  const char* buttons[2] = { "Button 1", "Button 2" };
  for (int b = 0; b < 2; ++b)
  {
    this->Buttons[b] = new QComboBox(device);
    // What a button can do in a ParaView view (fitting the scene is
    // ParaView's own Reset Camera there).
    this->Buttons[b]->addItem("nothing", vtkInteractorStylePhysicalCamera::ACTION_NONE);
    this->Buttons[b]->addItem("brake", vtkInteractorStylePhysicalCamera::ACTION_BRAKE);
    this->Buttons[b]->addItem("next preset", vtkInteractorStylePhysicalCamera::ACTION_NEXT_PRESET);
    this->Buttons[b]->addItem(
      "previous preset", vtkInteractorStylePhysicalCamera::ACTION_PREVIOUS_PRESET);
    this->Buttons[b]->addItem("reset camera", vtkInteractorStylePhysicalCamera::ACTION_FIT_SCENE);
    row(buttons[b], this->Buttons[b]);
  }
  form->setRowStretch(line, 1);
  return device;
}

// Each device control changes the kept settings as it says (a control of
// all axes, or of a half, sets each of them).
void pqPhysCamPanel::connectDeviceControls()
{
  connect(this->Port, &QLineEdit::editingFinished, this,
    [this]()
    {
      if (pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance())
      {
        navigation->setSerialPort(this->Port->text().trimmed());
      }
    });
  using Settings = pqPhysCamNavigation::DeviceSettings;
  const auto onValue = [this](QDoubleSpinBox* box, std::function<void(Settings&, double)> set)
  {
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      [this, set](double v) { this->deviceEdited([&set, v](Settings& s) { set(s, v); }); });
  };
  const auto onCheck = [this](QCheckBox* box, std::function<void(Settings&, bool)> set)
  {
    connect(box, &QCheckBox::toggled, this,
      [this, set](bool v) { this->deviceEdited([&set, v](Settings& s) { set(s, v); }); });
  };
  onValue(this->DeadZone, [](Settings& s, double v) { std::fill(s.DeadZone, s.DeadZone + 6, v); });
  onValue(this->Response, [](Settings& s, double v) { s.ResponseExponent = v; });
  onValue(this->Sensitivity[0],
    [](Settings& s, double v) { std::fill(s.Sensitivity, s.Sensitivity + 3, v); });
  onValue(this->Sensitivity[1],
    [](Settings& s, double v) { std::fill(s.Sensitivity + 3, s.Sensitivity + 6, v); });
  for (int a = 0; a < 6; ++a)
  {
    onCheck(this->Inverted[a], [a](Settings& s, bool v) { s.Inverted[a] = v; });
    onCheck(this->Enabled[a], [a](Settings& s, bool v) { s.Enabled[a] = v; });
    onValue(this->AxisDeadZone[a], [a](Settings& s, double v) { s.DeadZone[a] = v; });
    onValue(this->AxisSensitivity[a], [a](Settings& s, double v) { s.Sensitivity[a] = v; });
  }
  onCheck(this->Dominant, [](Settings& s, bool v) { s.DominantAxis = v; });
  for (int b = 0; b < 2; ++b)
  {
    QComboBox* box = this->Buttons[b];
    connect(box, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
      [this, box, b](int)
      {
        const int action = box->currentData().toInt();
        this->deviceEdited([b, action](Settings& s) { s.ButtonAction[b] = action; });
      });
  }
}

void pqPhysCamPanel::connectToNavigation()
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    this->setEnabled(false);
    return;
  }
  connect(navigation, &pqPhysCamNavigation::presetChanged, this,
    [this](const QString&) { this->showParameters(); });
  connect(navigation, &pqPhysCamNavigation::parametersChanged, this,
    [this]() { this->showParameters(); });
  connect(navigation, &pqPhysCamNavigation::parametersTold, this,
    [this](const QString& text, bool error) { this->tell(text, error); });
  connect(navigation, &pqPhysCamNavigation::movingChanged, this,
    [this](bool moving)
    {
      // The regimes change only while the camera moves: refreshed then.
      if (moving)
      {
        this->Refresh.start();
      }
      else
      {
        this->Refresh.stop();
        this->showRegimes();
        this->showParameters(); // the length (new data) may have scaled them
      }
    });
  connect(navigation, &pqPhysCamNavigation::deviceChanged, this,
    [this](const QString&, const QString&) { this->showDevice(); });
  this->showParameters();
  this->showRegimes();
  this->showDeviceSettings();
  this->showDevice();
  this->installEventFilter(this);
  for (const Row& row : this->Rows)
  {
    row.Slider->installEventFilter(this);
  }
  this->reportPlaces();
}

bool pqPhysCamPanel::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Message)
  {
    if (event->type() == QEvent::Resize)
    {
      this->fitMessage();
    }
    return QDockWidget::eventFilter(watched, event);
  }
  if (event->type() == QEvent::Move || event->type() == QEvent::Resize ||
    event->type() == QEvent::Show)
  {
    QTimer::singleShot(0, this, &pqPhysCamPanel::reportPlaces);
  }
  return QDockWidget::eventFilter(watched, event);
}

void pqPhysCamPanel::reportPlaces()
{
  // Where the panel's controls are on the screen (for scripts that click).
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation || !this->isVisible())
  {
    return;
  }
  QString line = "panel " + pqPhysCamNavigation::placeOf("save", this->SaveButton) + " " +
    pqPhysCamNavigation::placeOf("load", this->LoadButton);
  for (int k = 0; k < static_cast<int>(this->Rows.size()); ++k)
  {
    line += " " +
      pqPhysCamNavigation::placeOf(
        QString("slider%1").arg(k), this->Rows[static_cast<size_t>(k)].Slider);
  }
  for (int t = 0; t < this->Pages->count(); ++t)
  {
    const QRect tab = this->Pages->tabBar()->tabRect(t);
    line += " " +
      pqPhysCamNavigation::placeOfBox(QString("tab%1").arg(t),
        QRect(this->Pages->tabBar()->mapToGlobal(tab.topLeft()), tab.size()));
  }
  line += " " + pqPhysCamNavigation::placeOf("bind", this->BindButton);
  line += " " + pqPhysCamNavigation::placeOf("deviceshown", this->DeviceShown);
  line += " " + pqPhysCamNavigation::placeOf("port", this->Port) + " " +
    pqPhysCamNavigation::placeOf("deadzone", this->DeadZone) + " " +
    pqPhysCamNavigation::placeOf("response", this->Response) + " " +
    pqPhysCamNavigation::placeOf("move", this->Sensitivity[0]) + " " +
    pqPhysCamNavigation::placeOf("turn", this->Sensitivity[1]) + " " +
    pqPhysCamNavigation::placeOf("dominant", this->Dominant);
  for (int a = 0; a < 6; ++a)
  {
    line += " " + pqPhysCamNavigation::placeOf(QString("invert%1").arg(a), this->Inverted[a]);
    line += " " + pqPhysCamNavigation::placeOf(QString("on%1").arg(a), this->Enabled[a]);
    line += " " + pqPhysCamNavigation::placeOf(QString("zone%1").arg(a), this->AxisDeadZone[a]);
    line +=
      " " + pqPhysCamNavigation::placeOf(QString("sensitivity%1").arg(a), this->AxisSensitivity[a]);
  }
  for (int b = 0; b < 2; ++b)
  {
    line += " " + pqPhysCamNavigation::placeOf(QString("button%1").arg(b + 1), this->Buttons[b]);
  }
  navigation->report(line);
}

void pqPhysCamPanel::showDevice()
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  QStringList parts = navigation ? navigation->deviceIdentity() : QStringList();
  if (parts.isEmpty())
  {
    parts << NoDeviceText;
  }
  const QString text = parts.join(", ");
  this->DeviceShown->setToolTip(text);
  // A line each: the model, its ids, its serial number; each shortened in
  // its middle if it does not fit.
  const int width = std::max(this->DeviceShown->width(), 160);
  const QFontMetrics metrics = this->DeviceShown->fontMetrics();
  QStringList lines;
  for (const QString& part : parts)
  {
    lines << metrics.elidedText(part, Qt::ElideMiddle, width);
  }
  this->DeviceShown->setText(lines.join('\n'));
  if (navigation && text != this->DeviceReported)
  {
    this->DeviceReported = text;
    navigation->report("tab device " + text); // what the page shows, for scripts
  }
}

void pqPhysCamPanel::showParameters()
{
  vtkPhysicalCameraParameters* parameters = ParametersOf(pqPhysCamNavigation::instance());
  if (!parameters)
  {
    return;
  }
  this->Showing = true;
  for (int k = 0; k < physcam::sliders::Count; ++k)
  {
    Row& row = this->Rows[static_cast<size_t>(k)];
    const physcam::sliders::Spec& spec = physcam::sliders::Specs[k];
    if (!row.Slider->isSliderDown())
    {
      row.Scale.CentreOn(spec, parameters);
      double v[3];
      physcam::sliders::GetValue(spec, parameters, v);
      const QSignalBlocker block(row.Slider);
      row.Slider->setValue(
        static_cast<int>(std::lround(row.Scale.PositionOf(physcam::sliders::Largest(v)) * Steps)));
    }
    row.Title->setText(QString::fromStdString(physcam::sliders::Title(spec, parameters)));
  }
  this->Showing = false;
}

void pqPhysCamPanel::moved(int k, int position)
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  vtkPhysicalCameraParameters* parameters = ParametersOf(navigation);
  if (!parameters || this->Showing)
  {
    return;
  }
  Row& row = this->Rows[static_cast<size_t>(k)];
  const physcam::sliders::Spec& spec = physcam::sliders::Specs[k];
  physcam::sliders::Apply(spec, row.Scale, parameters, static_cast<double>(position) / Steps);
  const std::string title = physcam::sliders::Title(spec, parameters);
  row.Title->setText(QString::fromStdString(title));
  navigation->report(QString("slider %1 %2").arg(k).arg(QString::fromStdString(title)));
}

void pqPhysCamPanel::showDeviceSettings()
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    return;
  }
  const pqPhysCamNavigation::DeviceSettings s = navigation->deviceSettings();
  // Shown, not edited: deviceEdited ignores the controls' signals meanwhile.
  this->Showing = true;
  this->Port->setText(navigation->serialPort());
  this->DeadZone->setValue(s.DeadZone[0]);
  this->Response->setValue(s.ResponseExponent);
  this->Sensitivity[0]->setValue(s.Sensitivity[0]);
  this->Sensitivity[1]->setValue(s.Sensitivity[3]);
  for (int a = 0; a < 6; ++a)
  {
    this->Inverted[a]->setChecked(s.Inverted[a]);
    this->Enabled[a]->setChecked(s.Enabled[a]);
    this->AxisDeadZone[a]->setValue(s.DeadZone[a]);
    this->AxisSensitivity[a]->setValue(s.Sensitivity[a]);
  }
  this->Dominant->setChecked(s.DominantAxis);
  for (int b = 0; b < 2; ++b)
  {
    int index = this->Buttons[b]->findData(s.ButtonAction[b]);
    if (index < 0)
    {
      // An action the menu does not offer (set in the settings by hand): shown as it is.
      this->Buttons[b]->addItem(QString("action %1").arg(s.ButtonAction[b]), s.ButtonAction[b]);
      index = this->Buttons[b]->count() - 1;
    }
    this->Buttons[b]->setCurrentIndex(index);
  }
  this->Showing = false;
}

void pqPhysCamPanel::deviceEdited(
  const std::function<void(pqPhysCamNavigation::DeviceSettings&)>& change)
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation || this->Showing)
  {
    return;
  }
  // The kept settings with this one change: a control shows one axis, or
  // sets several, and the others keep what they had.
  pqPhysCamNavigation::DeviceSettings s = navigation->deviceSettings();
  change(s);
  navigation->setDeviceSettings(s);
  // The controls that show what changed with it (a group's axes).
  this->showDeviceSettings();
}

void pqPhysCamPanel::showRegimes()
{
  pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance();
  if (!navigation)
  {
    return;
  }
  vtkInteractorStylePhysicalCamera* model = navigation->model();
  vtkPhysicalCameraParameters* parameters = model->GetParameters();
  for (int a = 0; a < 6; ++a)
  {
    const bool rotation = a >= 3;
    const int axis = a % 3;
    const bool locked = rotation ? parameters->IsRotationConstrained(axis)
                                 : parameters->IsTranslationConstrained(axis);
    const bool isStatic =
      rotation ? model->GetRotationStatic(axis) : model->GetTranslationStatic(axis);
    const char* style = locked
      ? "background: #595959; color: #b3b3b3;"
      : (isStatic ? "background: #29519e; color: white;" : "background: #eb801a; color: black;");
    this->Regimes[a]->setStyleSheet(style);
    this->Regimes[a]->setToolTip(locked ? "locked" : (isStatic ? "static" : "dynamic"));
  }
  const bool body = parameters->GetCollisionRadius() > 0.0;
  this->Contact->setVisible(body);
  this->Contact->setStyleSheet(model->GetInContact() ? "background: #d62828; color: white;"
                                                     : "background: #595959; color: #b3b3b3;");
}

void pqPhysCamPanel::tell(const QString& text, bool error)
{
  // One line: a reason of several lines (a parameter file's refusal) is read
  // as one sentence, in the panel and in the report.
  this->MessageText = text.simplified();
  this->Message->setStyleSheet(error ? "color: #d62828;" : "");
  this->Message->setToolTip(this->MessageText);
  this->fitMessage();
  if (pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance())
  {
    navigation->report(this->MessageText);
  }
  QTimer::singleShot(0, this, &pqPhysCamPanel::reportPlaces);
}

void pqPhysCamPanel::fitMessage()
{
  // Wrapped at words, the lines hold a little less than the label's width
  // each: one line is kept in hand.
  const int width = std::max(1, this->Message->contentsRect().width());
  this->Message->setText(this->Message->fontMetrics().elidedText(
    this->MessageText, Qt::ElideMiddle, width * (MessageLines - 1)));
}

namespace
{
// Runs call with the parameters' errors caught (shown in the panel, not in
// ParaView's output window): the parameters give the reason as GetLastError.
template <typename Call>
bool Quietly(vtkPhysicalCameraParameters* parameters, const Call& call)
{
  vtkNew<vtkCallbackCommand> swallow;
  const unsigned long tag = parameters->AddObserver(vtkCommand::ErrorEvent, swallow);
  const bool done = call();
  parameters->RemoveObserver(tag);
  return done;
}
} // namespace

bool pqPhysCamPanel::save(const QString& fileName)
{
  return this->useFile(true, fileName);
}

bool pqPhysCamPanel::load(const QString& fileName)
{
  return this->useFile(false, fileName);
}

bool pqPhysCamPanel::useFile(bool save, const QString& fileName)
{
  vtkPhysicalCameraParameters* parameters = ParametersOf(pqPhysCamNavigation::instance());
  if (!parameters)
  {
    return false;
  }
  const QByteArray bytes = fileName.toLocal8Bit();
  if (!Quietly(parameters,
        [&]() {
          return save ? parameters->Save(bytes.constData()) : parameters->Load(bytes.constData());
        }))
  {
    this->tell(QString(save ? "not saved: " : "not loaded: ") +
        QString::fromUtf8(parameters->GetLastError()),
      true);
    return false;
  }
  if (!save)
  {
    this->showParameters();
  }
  this->tell((save ? "saved " : "loaded ") + fileName, false);
  return true;
}
