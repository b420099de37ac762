// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhysicalCameraInputSource
 * @brief   an input of the physical camera, sampled before each fixed step
 *
 * Input flows one way: a source (a 6-DOF device, a replayed session, a
 * program's own controller) is added to a vtkInteractorStylePhysicalCamera
 * with AddInputSource, and the style samples every source before each fixed
 * step of its model. A source knows no style. What it gives for a step:
 * six axes in [-1, 1] in the camera frame (translation x right, y up, z back;
 * rotation about the same axes), which the style scales by its maximum force
 * and torque and adds to the keys, the mouse and the other sources; and the
 * state of its buttons, which the style maps to actions (its button actions:
 * brake, next preset, ...).
 *
 * A source whose input changes while the camera is at rest (nothing steps
 * then) invokes InputEvent: the style observes it on its sources and starts
 * stepping, and the next step samples the new input. Its call data may be a
 * double*, the time on the steady clock (as GetStepTime) at which the input
 * changed: a style at rest then starts its clock at that time, so that the
 * change counts from when it happened, not from when the event loop got to
 * it (nullptr: now).
 */
#ifndef vtkPhysicalCameraInputSource_h
#define vtkPhysicalCameraInputSource_h

#include "vtkCommand.h" // For vtkCommand::UserEvent
#include "vtkObject.h"
#include "vtkPhysCamInteractorModule.h" // For export macro

class vtkRenderWindowInteractor;

class VTKPHYSCAMINTERACTOR_EXPORT vtkPhysicalCameraInputSource : public vtkObject
{
public:
  vtkTypeMacro(vtkPhysicalCameraInputSource, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Invoked by a source whose input changed while nothing may be sampling it.
  enum
  {
    InputEvent = vtkCommand::UserEvent + 7401
  };

  /**
   * The input for fixed step number step (counted by the style's model from
   * 0) of stepLength seconds: axes (six values in [-1, 1], zero when the
   * source gives nothing) and the buttons held (bit k: button k). Called on
   * the main thread before each step, in order; the same calls must give the
   * same values, so that a recorded input replays bit for bit.
   */
  virtual void Sample(long long step, double stepLength, double axes[6], unsigned int& buttons) = 0;

  ///@{
  /**
   * When the step being sampled begins, in seconds on the steady clock
   * (std::chrono::steady_clock, the clock of the X key times), while the
   * style steps in real time; NaN when it steps time it is given (Advance
   * called by the application). The style sets it just before each Sample.
   * Steps are taken late, all at once after a slow frame: a live source
   * gives each the input it had at the step's own time (a device keeps its
   * recent reports with the time each was read), so that a push counts for
   * as long as it lasted at any frame rate.
   */
  double GetStepTime();
  void SetStepTime(double steadySeconds);
  ///@}

  /**
   * Whether the source will give input at a later step without a new event
   * (a session being replayed): the camera keeps stepping meanwhile, even
   * when the input is zero now. False by default.
   */
  virtual bool IsActive();

  /**
   * Whether this source also reports its input as VTK's 3Dconnexion events
   * (TDxMotionEvent) on the interactor, for other styles. A style that
   * samples such a source ignores those events, so that nothing counts twice.
   * False by default.
   */
  virtual bool GetEmitsTDxEvents();

  /**
   * The interactor of the style the source was added to (nullptr when
   * removed), for sources that need the event loop (a device polls with its
   * timers). The style calls it; the default does nothing.
   */
  virtual void SetInteractor(vtkRenderWindowInteractor* interactor);

  ///@{
  /**
   * How many styles sample this source now (the style counts itself in and
   * out); a source may behave differently when nobody samples it (a replay
   * then plays in real time by itself).
   */
  int GetNumberOfSamplers();
  void AddSampler();
  void RemoveSampler();
  ///@}

protected:
  vtkPhysicalCameraInputSource();
  ~vtkPhysicalCameraInputSource() override;

private:
  vtkPhysicalCameraInputSource(const vtkPhysicalCameraInputSource&) = delete;
  void operator=(const vtkPhysicalCameraInputSource&) = delete;

  int Samplers = 0;
  double StepTime;
};

#endif
