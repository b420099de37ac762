// SPDX-License-Identifier: BSD-3-Clause
// The X server's key state, asked without waiting (the ParaView plugin's
// PhysCamXKeyState): on a real X server (xvfb-run), with keys held through
// xdotool; and what it answers when it cannot ask.
#include "PhysCamXKeyState.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

using physcam::XKeyState;

namespace
{
// A connection kept open for the whole run: an X server resets when its last
// client leaves, and refuses connections meanwhile; each test's own comes and goes.
class KeepTheServer : public ::testing::Environment
{
public:
  void SetUp() override
  {
    std::string why;
    ASSERT_TRUE(this->Keeper.Open(nullptr, why)) << why;
  }
  XKeyState Keeper;
};
const ::testing::Environment* const Kept = ::testing::AddGlobalTestEnvironment(new KeepTheServer);

// The answer to ticket for every keycode, waited for (polled) up to 10 s.
bool Keymap(XKeyState& keys, unsigned int ticket, std::vector<XKeyState::Answer>& map)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (keys.Poll(ticket, 8) == XKeyState::Waiting)
  {
    if (std::chrono::steady_clock::now() > end)
    {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  map.clear();
  for (unsigned int code = 0; code < 256; ++code)
  {
    map.push_back(keys.Poll(ticket, code));
  }
  keys.Forget(ticket);
  return true;
}

std::vector<XKeyState::Answer> AskNow(XKeyState& keys)
{
  const unsigned int ticket = keys.Ask();
  EXPECT_NE(ticket, 0u);
  std::vector<XKeyState::Answer> map;
  EXPECT_TRUE(Keymap(keys, ticket, map)) << "no answer within 10 s";
  return map;
}
} // namespace

TEST(XKeyState, AHeldKeyIsDownAndAReleasedOneUp)
{
  XKeyState keys;
  std::string why;
  ASSERT_TRUE(keys.Open(nullptr, why)) << why;
  ASSERT_EQ(std::system("xdotool keyup w"), 0);
  const std::vector<XKeyState::Answer> before = AskNow(keys);
  ASSERT_EQ(before.size(), 256u);
  ASSERT_EQ(std::system("xdotool keydown w"), 0);
  const std::vector<XKeyState::Answer> held = AskNow(keys);
  ASSERT_EQ(std::system("xdotool keyup w"), 0);
  const std::vector<XKeyState::Answer> after = AskNow(keys);
  // Exactly one key went down with W, and it is up again after.
  int changed = 0;
  for (unsigned int code = 0; code < 256; ++code)
  {
    EXPECT_NE(before[code], XKeyState::Waiting);
    if (before[code] == XKeyState::Up && held[code] == XKeyState::Down)
    {
      ++changed;
      EXPECT_EQ(after[code], XKeyState::Up) << "keycode " << code;
    }
  }
  EXPECT_EQ(changed, 1);
}

TEST(XKeyState, TicketsAreBoundedAndForgotten)
{
  XKeyState keys;
  std::string why;
  ASSERT_TRUE(keys.Open(nullptr, why)) << why;
  std::vector<unsigned int> tickets;
  for (int i = 0; i < XKeyState::MaxWaiting; ++i)
  {
    tickets.push_back(keys.Ask());
    EXPECT_NE(tickets.back(), 0u);
  }
  EXPECT_EQ(keys.Ask(), 0u) << "more queries than MaxWaiting";
  // Forgotten unanswered: the answers that come are dropped, and the
  // connection still answers new queries.
  for (unsigned int t : tickets)
  {
    keys.Forget(t);
  }
  EXPECT_EQ(keys.Poll(tickets.front(), 25), XKeyState::Lost);
  std::vector<XKeyState::Answer> map;
  const unsigned int again = keys.Ask();
  ASSERT_NE(again, 0u);
  EXPECT_TRUE(Keymap(keys, again, map));
}

TEST(XKeyState, WithoutAServerItSaysWhyAndAnswersLost)
{
  XKeyState keys;
  std::string why;
  EXPECT_FALSE(keys.Open("127.0.0.1:5999", why)); // no X server there
  EXPECT_NE(why.find("127.0.0.1:5999"), std::string::npos) << why;
  EXPECT_FALSE(keys.IsOpen());
  EXPECT_EQ(keys.Ask(), 0u);
  EXPECT_EQ(keys.Poll(1, 25), XKeyState::Lost);
  keys.Forget(1); // harmless
  // A keycode beyond X's range is refused, not read out of bounds.
  ASSERT_TRUE(keys.Open(nullptr, why)) << why;
  const unsigned int ticket = keys.Ask();
  ASSERT_NE(ticket, 0u);
  EXPECT_EQ(keys.Poll(ticket, 256), XKeyState::Lost);
  EXPECT_EQ(keys.Poll(ticket, 1u << 31), XKeyState::Lost);
}
