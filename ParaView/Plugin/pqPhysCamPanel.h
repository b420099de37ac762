// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera's panel (a dock), on two pages. Camera: the regime of
 * each axis (static, dynamic, locked) and the contact while the camera
 * moves, the eight sliders of its parameters (PhysCamSliders.h: the
 * walkthrough's), and the saving and loading of a parameter file. Device:
 * the 6-DOF device's serial port, dead zone, sensitivity, response, inverted
 * axes, dominant axis and its buttons' actions, kept in ParaView's settings.
 * It works on the navigation's model (pqPhysCamNavigation).
 */
#ifndef pqPhysCamPanel_h
#define pqPhysCamPanel_h

#include "PhysCamSliders.h"
#include "pqPhysCamNavigation.h"

#include <QDockWidget>
#include <QTimer>

#include <functional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSlider;
class QTabWidget;

class pqPhysCamPanel : public QDockWidget
{
  Q_OBJECT

public:
  pqPhysCamPanel(QWidget* parent = nullptr);
  ~pqPhysCamPanel() override;

  /// Saves to / loads from a parameter file; false, with the reason shown, on failure.
  bool save(const QString& fileName);
  bool load(const QString& fileName);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void connectToNavigation();
  void reportPlaces();
  /// The sliders and their titles from the parameters (centred again: after a
  /// preset or a file).
  void showParameters();
  void showRegimes();
  void showDevice(); ///< the device connected, on the Device page
  void moved(int k, int position);
  void tell(const QString& text, bool error);
  /// The message shortened to the lines of its place.
  void fitMessage();
  bool useFile(bool save, const QString& fileName);
  /// The Device page: the serial port, the pipeline of all axes and of each, the buttons.
  QWidget* makeDevicePage();
  void connectDeviceControls();
  /// The device's controls from the kept settings, and back.
  void showDeviceSettings();
  /// A device control changed: change applied to the kept settings.
  void deviceEdited(const std::function<void(pqPhysCamNavigation::DeviceSettings&)>& change);

  struct Row
  {
    QLabel* Title = nullptr;
    QSlider* Slider = nullptr;
    physcam::sliders::Scale Scale;
  };
  std::vector<Row> Rows;
  QLabel* Regimes[6] = {};
  QLabel* Contact = nullptr;
  QLabel* Message = nullptr;
  QString MessageText;
  QString DeviceReported; ///< the device's text last reported
  static constexpr const char* NoDeviceText = "none connected";
  static constexpr int MessageLines = 4;
  QWidget* SaveButton = nullptr;
  QWidget* LoadButton = nullptr;
  QWidget* BindButton = nullptr;
  QTabWidget* Pages = nullptr;
  QLabel* DeviceShown = nullptr; ///< the device connected, as it says of itself
  QLineEdit* Port = nullptr;
  QDoubleSpinBox* DeadZone = nullptr;
  QDoubleSpinBox* Sensitivity[2] = {};
  QDoubleSpinBox* Response = nullptr;
  QCheckBox* Inverted[6] = {};
  // Each axis's own: on/off, dead zone, sensitivity.
  QCheckBox* Enabled[6] = {};
  QDoubleSpinBox* AxisDeadZone[6] = {};
  QDoubleSpinBox* AxisSensitivity[6] = {};
  QCheckBox* Dominant = nullptr;
  QComboBox* Buttons[2] = {};
  QTimer Refresh;
  bool Showing = false;
};

#endif
