// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamXKeyState.h"

#include <cstdlib>
#include <cstring>

#ifdef PHYSCAM_HAVE_XCB
#include <xcb/xcb.h>
#include <xcb/xcbext.h> // xcb_poll_for_reply
#endif

namespace physcam
{

XKeyState::~XKeyState()
{
  this->Close();
}

XKeyState::Query* XKeyState::Find(unsigned int ticket)
{
  if (ticket == 0)
  {
    return nullptr;
  }
  for (Query& q : this->Queries)
  {
    if (q.Ticket == ticket)
    {
      return &q;
    }
  }
  return nullptr;
}

#ifdef PHYSCAM_HAVE_XCB

bool XKeyState::Open(const char* display, std::string& why)
{
  if (this->Connection)
  {
    return true;
  }
  const char* name = display ? display : std::getenv("DISPLAY");
  if (!name || !*name)
  {
    why = "no X display is named (DISPLAY is not set)";
    return false;
  }
  xcb_connection_t* c = xcb_connect(name, nullptr);
  if (!c || xcb_connection_has_error(c))
  {
    why = std::string("cannot connect to the X display ") + name;
    if (c)
    {
      xcb_disconnect(c);
    }
    return false;
  }
  this->Connection = c;
  return true;
}

void XKeyState::Close()
{
  if (this->Connection)
  {
    xcb_disconnect(static_cast<xcb_connection_t*>(this->Connection));
    this->Connection = nullptr;
  }
  for (Query& q : this->Queries)
  {
    q = Query();
  }
}

unsigned int XKeyState::Ask()
{
  auto* c = static_cast<xcb_connection_t*>(this->Connection);
  if (!c || xcb_connection_has_error(c))
  {
    return 0;
  }
  for (Query& q : this->Queries)
  {
    if (q.Ticket == 0)
    {
      const xcb_query_keymap_cookie_t cookie = xcb_query_keymap(c);
      xcb_flush(c);
      if (cookie.sequence == 0)
      {
        // The counter wrapped to 0, the ticket of no query: this one goes unasked.
        xcb_discard_reply(c, cookie.sequence);
        return 0;
      }
      q = Query();
      q.Ticket = cookie.sequence;
      return q.Ticket;
    }
  }
  return 0;
}

XKeyState::Answer XKeyState::Poll(unsigned int ticket, unsigned int keycode)
{
  Query* q = this->Find(ticket);
  auto* c = static_cast<xcb_connection_t*>(this->Connection);
  if (!q || !c || keycode > 255)
  {
    return Lost;
  }
  if (!q->Answered)
  {
    void* reply = nullptr;
    xcb_generic_error_t* error = nullptr;
    // Reads what the connection has received, never waits for more.
    if (!xcb_poll_for_reply(c, q->Ticket, &reply, &error))
    {
      return xcb_connection_has_error(c) ? Lost : Waiting;
    }
    q->Answered = true;
    q->Failed = reply == nullptr;
    if (reply)
    {
      std::memcpy(q->Keys, static_cast<xcb_query_keymap_reply_t*>(reply)->keys, sizeof(q->Keys));
    }
    std::free(reply);
    std::free(error);
  }
  if (q->Failed)
  {
    return Lost;
  }
  return (q->Keys[keycode / 8] >> (keycode % 8)) & 1 ? Down : Up;
}

void XKeyState::Forget(unsigned int ticket)
{
  Query* q = this->Find(ticket);
  if (!q)
  {
    return;
  }
  auto* c = static_cast<xcb_connection_t*>(this->Connection);
  if (!q->Answered && c)
  {
    xcb_discard_reply(c, q->Ticket);
  }
  *q = Query();
}

#else

bool XKeyState::Open(const char*, std::string& why)
{
  why = "this build has no xcb";
  return false;
}

void XKeyState::Close() {}

unsigned int XKeyState::Ask()
{
  return 0;
}

XKeyState::Answer XKeyState::Poll(unsigned int, unsigned int)
{
  return Lost;
}

void XKeyState::Forget(unsigned int) {}

#endif

} // namespace physcam
