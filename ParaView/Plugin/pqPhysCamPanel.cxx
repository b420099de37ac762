// SPDX-License-Identifier: BSD-3-Clause
#include "pqPhysCamPanel.h"

#include "pqPhysCamNavigation.h"
#include "vtkInteractorStylePhysicalCamera.h"
#include "vtkPhysicalCameraParameters.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

namespace
{
constexpr int Steps = 1000; // a slider's positions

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
  for (int k = 0; k < physcam::sliders::Count; ++k)
  {
    Row row;
    row.Title = new QLabel(body);
    row.Slider = new QSlider(Qt::Horizontal, body);
    row.Slider->setObjectName(QString("PhysCamSlider%1").arg(k));
    row.Slider->setRange(0, Steps);
    grid->addWidget(row.Title, 2 * k, 0);
    grid->addWidget(row.Slider, 2 * k + 1, 0);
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
  files->addWidget(saveButton);
  files->addWidget(loadButton);
  files->addStretch();
  layout->addLayout(files);
  this->Message = new QLabel(body);
  this->Message->setWordWrap(true);
  layout->addWidget(this->Message);
  layout->addStretch();
  // As wide as the sliders need, whatever the message says (a long one
  // wraps): the controls stay where they are.
  body->setFixedWidth(300);
  this->setWidget(body);
  connect(saveButton, &QPushButton::clicked, this,
    [this]()
    {
      const QString name = QFileDialog::getSaveFileName(this, "Save the physical camera's parameters",
        QString(), "PhysCam parameters (*.json)");
      if (!name.isEmpty())
      {
        this->save(name);
      }
    });
  connect(loadButton, &QPushButton::clicked, this,
    [this]()
    {
      const QString name = QFileDialog::getOpenFileName(this, "Load the physical camera's parameters",
        QString(), "PhysCam parameters (*.json);;All files (*)");
      if (!name.isEmpty())
      {
        this->load(name);
      }
    });
  this->Refresh.setInterval(100);
  connect(&this->Refresh, &QTimer::timeout, this, &pqPhysCamPanel::showRegimes);
  QTimer::singleShot(0, this, &pqPhysCamPanel::connectToNavigation);
}

pqPhysCamPanel::~pqPhysCamPanel() = default;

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
  this->showParameters();
  this->showRegimes();
  this->installEventFilter(this);
  for (const Row& row : this->Rows)
  {
    row.Slider->installEventFilter(this);
  }
  this->reportPlaces();
}

bool pqPhysCamPanel::eventFilter(QObject* watched, QEvent* event)
{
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
      pqPhysCamNavigation::placeOf(QString("slider%1").arg(k), this->Rows[static_cast<size_t>(k)].Slider);
  }
  navigation->report(line);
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
    const bool isStatic = rotation ? model->GetRotationStatic(axis) : model->GetTranslationStatic(axis);
    const char* style = locked ? "background: #595959; color: #b3b3b3;"
                               : (isStatic ? "background: #29519e; color: white;"
                                           : "background: #eb801a; color: black;");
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
  this->Message->setStyleSheet(error ? "color: #d62828;" : "");
  this->Message->setText(text);
  if (pqPhysCamNavigation* navigation = pqPhysCamNavigation::instance())
  {
    navigation->report(text);
  }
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
        [&]() { return save ? parameters->Save(bytes.constData()) : parameters->Load(bytes.constData()); }))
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
