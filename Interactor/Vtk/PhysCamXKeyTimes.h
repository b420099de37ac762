// SPDX-License-Identifier: BSD-3-Clause
/**
 * When the X server saw each key and mouse button go down and up, and the
 * pointer move, for the style's key timeline and mouse drags. An event
 * waits in the queue while a frame renders (half a second on a volume in
 * software); handled after it, it would be stamped half a second late. X
 * stamps every input event with the server's time in milliseconds: these
 * functions record that stamp as Xlib reads each event from the connection
 * (Xlib's wire-to-event hook for KeyPress, KeyRelease, ButtonPress,
 * ButtonRelease and MotionNotify, which hands the event on unchanged), and
 * give it back, mapped to the steady clock, when the event is handled.
 *
 * The mapping: the steady clock's time of a server stamp s is s + offset.
 * Local X servers (Xorg, Xvfb, Xwayland) stamp with the system's monotonic
 * clock, the steady clock's own: offset 0. For a server whose stamps are not
 * of the last minute (a remote one), offset is the smallest (read time -
 * stamp) seen so far, which events read at once (the window idle) make
 * tight. Plain C++ over Xlib; without X (another window
 * system) every call says "no time" and the style stamps events as they
 * are handled.
 */
#ifndef PhysCamXKeyTimes_h
#define PhysCamXKeyTimes_h

namespace physcam
{
namespace xkeys
{

/// Records the server times of key events on display (an X Display*) from now on; idempotent.
/// False when this build has no X or display is null.
bool Watch(void* display);

/**
 * The time on the steady clock (seconds since its epoch) at which the
 * server saw the oldest recorded key event of that kind (press or release)
 * for keysym (a keysym name: "w", "Left") that was not taken yet. Older
 * recorded events of other keys stay. False when none is recorded (the
 * event came before Watch, or the display is not watched).
 */
bool Take(void* display, bool press, const char* keysym, double& steadySeconds);

/// The same for a mouse button (X's numbers: 1 left, 2 middle, 3 right, 4 and 5 the wheel).
bool TakeButton(void* display, bool press, unsigned int button, double& steadySeconds);

/// The same for the pointer's motion (the oldest motion event not taken yet).
bool TakeMotion(void* display, double& steadySeconds);

/**
 * Whether a key, button or motion event of display waits in Xlib's queue,
 * read from the server but not handled yet (it came while a frame rendered).
 * Reads what the connection has already received first, without waiting for
 * more. False without X or for a null display.
 */
bool InputWaiting(void* display);

} // namespace xkeys
} // namespace physcam

#endif
