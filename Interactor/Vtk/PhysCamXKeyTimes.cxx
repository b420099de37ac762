// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamXKeyTimes.h"
#include "PhysCamServerClock.h"

#ifdef PHYSCAM_HAVE_X11
// The standard headers first: Xlibint.h defines min and max as macros.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <mutex>
#include <vector>

#include <X11/Xlib.h>
#include <X11/Xlibint.h>
#undef min
#undef max
#endif

namespace physcam
{
namespace xkeys
{

#ifdef PHYSCAM_HAVE_X11
namespace
{
using WireToEvent = Bool (*)(Display*, XEvent*, xEvent*);

struct Stamp
{
  int Type;          // KeyPress, KeyRelease, ButtonPress or ButtonRelease
  unsigned int Code; // the keycode, or the button
  Time ServerTime; // ms, wraps every 49.7 days
  double Read;     // steady clock when Xlib read it
};

struct Watched
{
  Display* Dpy = nullptr;
  // Xlib's converters before ours: KeyPress, KeyRelease, ButtonPress,
  // ButtonRelease, MotionNotify.
  WireToEvent Previous[5] = { nullptr, nullptr, nullptr, nullptr, nullptr };
  std::deque<Stamp> Stamps;
  std::deque<Stamp> Motions; // apart: a stream of motion never pushes out a key
  ServerClock Clock;         // the server's stamps on the steady clock
};

// Xlib's hooks carry no user data: the watched displays are found by pointer.
std::mutex Lock;
std::vector<Watched>& Displays()
{
  static std::vector<Watched> displays;
  return displays;
}

double SteadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Watched* Find(Display* dpy)
{
  for (Watched& w : Displays())
  {
    if (w.Dpy == dpy)
    {
      return &w;
    }
  }
  return nullptr;
}

// At most this many stamps wait (events of other windows of the display that
// no style takes); the oldest go first.
constexpr std::size_t MaxStamps = 256;

// The event types watched, from KeyPress (2) to MotionNotify (6).
constexpr int FirstType = KeyPress;
constexpr int LastType = MotionNotify;
static_assert(LastType - FirstType == 4, "five event types");
constexpr std::size_t MaxMotions = 64;

Bool Hook(Display* dpy, XEvent* re, xEvent* event)
{
  const int type = event->u.u.type & 0x7f;
  WireToEvent previous = nullptr;
  {
    std::lock_guard<std::mutex> guard(Lock);
    Watched* w = Find(dpy);
    if (w && type >= FirstType && type <= LastType)
    {
      previous = w->Previous[type - FirstType];
    }
  }
  const Bool kept = previous ? previous(dpy, re, event) : False;
  // The wheel's buttons (4 to 7) count on press only: their releases are not kept.
  const bool wheelRelease = kept && re->type == ButtonRelease && re->xbutton.button >= 4;
  if (kept && re->type >= FirstType && re->type <= LastType && !wheelRelease)
  {
    const bool key = re->type == KeyPress || re->type == KeyRelease;
    std::lock_guard<std::mutex> guard(Lock);
    Watched* w = Find(dpy);
    if (w && re->type == MotionNotify)
    {
      w->Motions.push_back({ MotionNotify, 0, re->xmotion.time, SteadyNow() });
      while (w->Motions.size() > MaxMotions)
      {
        w->Motions.pop_front();
      }
    }
    else if (w)
    {
      w->Stamps.push_back({ re->type, key ? re->xkey.keycode : re->xbutton.button,
        key ? re->xkey.time : re->xbutton.time, SteadyNow() });
      while (w->Stamps.size() > MaxStamps)
      {
        w->Stamps.pop_front();
      }
    }
  }
  return kept;
}
} // namespace

bool Watch(void* display)
{
  Display* dpy = static_cast<Display*>(display);
  if (!dpy)
  {
    return false;
  }
  std::lock_guard<std::mutex> guard(Lock);
  if (Find(dpy))
  {
    return true;
  }
  Watched w;
  w.Dpy = dpy;
  Displays().push_back(w);
  Watched& added = Displays().back();
  XLockDisplay(dpy);
  for (int type = FirstType; type <= LastType; ++type)
  {
    added.Previous[type - FirstType] = XESetWireToEvent(dpy, type, Hook);
  }
  XUnlockDisplay(dpy);
  return true;
}

namespace
{
// The oldest stamp of that type and code, taken, on the steady clock.
bool TakeStamp(Watched& watched, int type, unsigned int code, double& steadySeconds)
{
  Watched* w = &watched;
  std::deque<Stamp>& stamps = type == MotionNotify ? w->Motions : w->Stamps;
  for (auto it = stamps.begin(); it != stamps.end(); ++it)
  {
    if (it->Type == type && it->Code == code)
    {
      steadySeconds =
        w->Clock.ToSteady(static_cast<std::uint32_t>(it->ServerTime), it->Read, SteadyNow());
      stamps.erase(it);
      return true;
    }
  }
  return false;
}
} // namespace

bool Take(void* display, bool press, const char* keysym, double& steadySeconds)
{
  Display* dpy = static_cast<Display*>(display);
  if (!dpy || !keysym)
  {
    return false;
  }
  const KeySym sym = XStringToKeysym(keysym);
  // The keysym VTK reports may be the shifted one ("W"): match the key itself.
  const unsigned int code = sym == NoSymbol ? 0 : XKeysymToKeycode(dpy, sym);
  std::lock_guard<std::mutex> guard(Lock);
  Watched* w = Find(dpy);
  if (!w || code == 0)
  {
    return false;
  }
  return TakeStamp(*w, press ? KeyPress : KeyRelease, code, steadySeconds);
}

bool TakeMotion(void* display, double& steadySeconds)
{
  Display* dpy = static_cast<Display*>(display);
  if (!dpy)
  {
    return false;
  }
  std::lock_guard<std::mutex> guard(Lock);
  Watched* w = Find(dpy);
  return w && TakeStamp(*w, MotionNotify, 0, steadySeconds);
}

bool TakeButton(void* display, bool press, unsigned int button, double& steadySeconds)
{
  Display* dpy = static_cast<Display*>(display);
  if (!dpy || button == 0)
  {
    return false;
  }
  std::lock_guard<std::mutex> guard(Lock);
  Watched* w = Find(dpy);
  return w && TakeStamp(*w, press ? ButtonPress : ButtonRelease, button, steadySeconds);
}

namespace
{
// Xlib calls this for each queued event: it notes input and takes none.
Bool NoteInput(Display*, XEvent* event, XPointer found)
{
  if (event->type >= FirstType && event->type <= LastType)
  {
    *reinterpret_cast<bool*>(found) = true;
  }
  return False;
}
} // namespace

bool InputWaiting(void* display)
{
  Display* dpy = static_cast<Display*>(display);
  if (!dpy)
  {
    return false;
  }
  // XCheckIfEvent reads what has arrived without blocking and offers every
  // queued event to the predicate; as the predicate takes none, the queue
  // stays as it was.
  bool found = false;
  XEvent unused;
  XCheckIfEvent(dpy, &unused, NoteInput, reinterpret_cast<XPointer>(&found));
  return found;
}

#else

bool Watch(void*)
{
  return false;
}

bool Take(void*, bool, const char*, double&)
{
  return false;
}

bool TakeButton(void*, bool, unsigned int, double&)
{
  return false;
}

bool TakeMotion(void*, double&)
{
  return false;
}

bool InputWaiting(void*)
{
  return false;
}

#endif

} // namespace xkeys
} // namespace physcam
