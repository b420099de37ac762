// SPDX-License-Identifier: BSD-3-Clause
/**
 * Wakes an X event loop from another thread. VTK's X interactor sleeps in
 * select() on its display connection until an X event comes or its next
 * timer is due, and in VTK 9.1 it wakes every millisecond while a timer
 * shorter than a second is armed. A device at rest must therefore not poll
 * with a short timer: its reader thread, which sees the first report of a
 * touch at once, wakes the loop instead, with a synthetic Expose event
 * sent to the window over a connection of its own (xcb, which is safe to
 * use from any thread and never ends the process on an X error). The
 * interactor turns the Expose into VTK's ExposeEvent, where the device
 * polls.
 *
 * Plain C++; without X in the build, Open() says false and the device
 * polls with its resting timer instead.
 */
#ifndef PhysCamXWake_h
#define PhysCamXWake_h

#include <memory>
#include <string>

namespace physcam
{
namespace devices
{

class XWaker
{
public:
  XWaker();
  ~XWaker();
  XWaker(const XWaker&) = delete;
  XWaker& operator=(const XWaker&) = delete;

  /**
   * Connects to the X display whose Xlib connection is xlibDisplay (a
   * Display*), for window. Main thread. False, with why, when there is no
   * X in this build, no display or window, or the server refuses.
   */
  bool Open(void* xlibDisplay, unsigned long window, std::string& why);

  /// The window's size, carried by the Expose (VTK takes it as the event size).
  void SetSize(int width, int height);

  /// Sends the Expose and flushes; any thread. False when not open or the connection broke.
  bool Wake();

  bool IsOpen() const;
  void Close();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace devices
} // namespace physcam

#endif
