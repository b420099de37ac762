// SPDX-License-Identifier: BSD-3-Clause
/**
 * Which keys the X server holds down, asked on a connection of the plugin's
 * own, never waiting for the answer.
 *
 * What it is for: X repeats a held key as a release and a press with the same
 * time stamp. Qt tells such a release from a real one by looking for the
 * repeat's press right behind it in its queue; on a busy machine that press
 * may not have been read yet, and Qt hands the repeat's release on as a real
 * one (and the press after it as a new press). The server generates the
 * repeat's release and press together, and for it the key stays down. So a
 * query sent once the release has come answers: up, it was a real release (a
 * press after it is a new one, stamped later); down, a press is on its way
 * (the repeat's, with the release's stamp, or a new press).
 *
 * Plain C++ over xcb; without xcb (a build without it) Open fails, and the
 * plugin takes Qt's word.
 */
#ifndef PhysCamXKeyState_h
#define PhysCamXKeyState_h

#include <string>

namespace physcam
{

class XKeyState
{
public:
  XKeyState() = default;
  ~XKeyState();
  XKeyState(const XKeyState&) = delete;
  XKeyState& operator=(const XKeyState&) = delete;

  /// Connects to display (null: $DISPLAY). False, with why, if it cannot;
  /// true at once if connected already.
  bool Open(const char* display, std::string& why);
  bool IsOpen() const { return this->Connection != nullptr; }
  void Close();

  /// Sends a query of the keys' state: its ticket, or 0 when none could be
  /// sent (not open, or MaxWaiting queries wait already).
  unsigned int Ask();

  enum Answer
  {
    Waiting, ///< no answer yet
    Down,    ///< the key was down when the server answered
    Up,      ///< it was up
    Lost     ///< no answer will come (the connection broke, or an unknown ticket)
  };
  /// The answer for keycode to the query of ticket, without waiting. An
  /// answer, once read, is kept until Forget(ticket).
  Answer Poll(unsigned int ticket, unsigned int keycode);
  /// The query of ticket is of no more use (its answer, if it comes, is dropped).
  void Forget(unsigned int ticket);

  static constexpr int MaxWaiting = 32;

private:
  struct Query
  {
    unsigned int Ticket = 0;
    bool Answered = false;
    bool Failed = false;
    unsigned char Keys[32] = {}; ///< one bit per keycode
  };
  Query* Find(unsigned int ticket);
  void* Connection = nullptr; ///< xcb_connection_t
  Query Queries[MaxWaiting];
};

} // namespace physcam

#endif
