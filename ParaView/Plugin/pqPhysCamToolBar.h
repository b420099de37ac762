// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera's toolbar: on and off, the preset, the target (the
 * camera, a light of the view, the active source's representation, an orbit
 * about the view's center of rotation), the brake, the
 * viscosity field (a menu of the point arrays of the pipeline's 3D images),
 * and the 6-DOF device's status (its name, or what went wrong with it). It
 * follows the navigation (pqPhysCamNavigation): a preset chosen by its key
 * shows here, and what is chosen here is kept in ParaView's settings.
 */
#ifndef pqPhysCamToolBar_h
#define pqPhysCamToolBar_h

#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QToolButton;

class pqPhysCamToolBar : public QToolBar
{
  Q_OBJECT

public:
  pqPhysCamToolBar(QWidget* parent = nullptr);
  ~pqPhysCamToolBar() override;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void connectToNavigation();
  void reportPlaces();

  QAction* Enable = nullptr;
  QAction* Brake = nullptr;
  QAction* Record = nullptr;
  QAction* LoadPath = nullptr;
  QComboBox* Presets = nullptr;
  QComboBox* Targets = nullptr;
  QLabel* Device = nullptr;
  QToolButton* Field = nullptr;
  QMenu* FieldMenu = nullptr;
  void fillFieldMenu();
};

#endif
