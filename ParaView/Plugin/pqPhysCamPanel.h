// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera's panel (a dock): the regime of each axis (static,
 * dynamic, locked) and the contact while the camera moves, the eight
 * sliders of its parameters (PhysCamSliders.h: the walkthrough's), and the
 * saving and loading of a parameter file. It works on the navigation's model
 * (pqPhysCamNavigation).
 */
#ifndef pqPhysCamPanel_h
#define pqPhysCamPanel_h

#include "PhysCamSliders.h"

#include <QDockWidget>
#include <QTimer>

#include <vector>

class QLabel;
class QSlider;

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
  void moved(int k, int position);
  void tell(const QString& text, bool error);
  bool useFile(bool save, const QString& fileName);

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
  QWidget* SaveButton = nullptr;
  QWidget* LoadButton = nullptr;
  QTimer Refresh;
  bool Showing = false;
};

#endif
