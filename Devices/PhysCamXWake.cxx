// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamXWake.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#ifdef PHYSCAM_HAVE_XCB
#include <X11/Xlib.h>
#include <xcb/xcb.h>
#endif

namespace physcam
{
namespace devices
{

struct XWaker::Internals
{
  std::mutex Lock; // the connection: Wake from the reader, Close from the main thread
#ifdef PHYSCAM_HAVE_XCB
  xcb_connection_t* Connection = nullptr;
#endif
  unsigned long Window = 0;
  std::atomic<int> Width{ 0 };
  std::atomic<int> Height{ 0 };
};

XWaker::XWaker()
  : Impl(new Internals)
{
}

XWaker::~XWaker()
{
  this->Close();
}

bool XWaker::Open(void* xlibDisplay, unsigned long window, std::string& why)
{
  this->Close();
#ifdef PHYSCAM_HAVE_XCB
  if (!xlibDisplay || window == 0)
  {
    why = "the render window has no X display or window yet";
    return false;
  }
  const char* name = DisplayString(static_cast<Display*>(xlibDisplay));
  xcb_connection_t* connection = xcb_connect(name, nullptr);
  if (!connection || xcb_connection_has_error(connection))
  {
    why = std::string("the X display ") + (name ? name : "(unnamed)") +
      " refused a second connection";
    if (connection)
    {
      xcb_disconnect(connection);
    }
    return false;
  }
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  this->Impl->Connection = connection;
  this->Impl->Window = window;
  return true;
#else
  (void)xlibDisplay;
  (void)window;
  why = "this build has no X (xcb)";
  return false;
#endif
}

void XWaker::SetSize(int width, int height)
{
  this->Impl->Width = width;
  this->Impl->Height = height;
}

bool XWaker::Wake()
{
#ifdef PHYSCAM_HAVE_XCB
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  xcb_connection_t* connection = this->Impl->Connection;
  if (!connection || xcb_connection_has_error(connection))
  {
    return false;
  }
  // xcb_send_event takes the event as 32 bytes.
  char bytes[32];
  std::memset(bytes, 0, sizeof(bytes));
  auto* expose = reinterpret_cast<xcb_expose_event_t*>(bytes);
  expose->response_type = XCB_EXPOSE;
  expose->window = static_cast<xcb_window_t>(this->Impl->Window);
  expose->x = 0;
  expose->y = 0;
  expose->width = static_cast<uint16_t>(std::max(0, std::min(65535, this->Impl->Width.load())));
  expose->height = static_cast<uint16_t>(std::max(0, std::min(65535, this->Impl->Height.load())));
  expose->count = 0;
  // Mask 0: delivered to the window's creator (the interactor), and only to it.
  xcb_send_event(connection, 0, expose->window, XCB_EVENT_MASK_NO_EVENT, bytes);
  if (xcb_flush(connection) <= 0)
  {
    return false;
  }
  // Errors (a window already gone) come back as events: read and dropped,
  // so that nothing accumulates.
  while (xcb_generic_event_t* e = xcb_poll_for_event(connection))
  {
    std::free(e);
  }
  return true;
#else
  return false;
#endif
}

bool XWaker::IsOpen() const
{
#ifdef PHYSCAM_HAVE_XCB
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  return this->Impl->Connection != nullptr;
#else
  return false;
#endif
}

void XWaker::Close()
{
#ifdef PHYSCAM_HAVE_XCB
  std::lock_guard<std::mutex> guard(this->Impl->Lock);
  if (this->Impl->Connection)
  {
    xcb_disconnect(this->Impl->Connection);
    this->Impl->Connection = nullptr;
  }
  this->Impl->Window = 0;
#endif
}

} // namespace devices
} // namespace physcam
