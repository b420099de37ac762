// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamKeyBindings.h"

#include <cctype>

namespace physcam
{
const KeyBinding KeyBindings[NumberOfKeyBindings] = {
  { "w", 2, -1.0 },
  { "s", 2, +1.0 },
  { "a", 0, -1.0 },
  { "d", 0, +1.0 },
  { "r", 1, +1.0 },
  { "f", 1, -1.0 },
  { "Up", 3, +1.0 },
  { "Down", 3, -1.0 },
  { "Left", 4, +1.0 },
  { "Right", 4, -1.0 },
  { "q", 5, +1.0 },
  { "e", 5, -1.0 },
};

std::string KeyName(const char* keysym)
{
  std::string key = keysym ? keysym : "";
  if (key.size() == 1)
  {
    key[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(key[0])));
  }
  return key;
}

int BindingOf(const std::string& key)
{
  for (int k = 0; k < NumberOfKeyBindings; ++k)
  {
    if (key == KeyBindings[k].KeySym)
    {
      return k;
    }
  }
  return -1;
}

KeyCommand CommandOf(const std::string& key)
{
  if (PresetOfKey(key) >= 0)
  {
    return KeyCommand::Preset;
  }
  if (key == "space")
  {
    return KeyCommand::Brake;
  }
  if (key == "h" || key == "F1")
  {
    return KeyCommand::Help;
  }
  if (key == "t")
  {
    return KeyCommand::Target;
  }
  if (key == "Home")
  {
    return KeyCommand::Home;
  }
  return key == "Escape" ? KeyCommand::Quit : KeyCommand::None;
}

int PresetOfKey(const std::string& key)
{
  if (key.size() != 1 || key[0] < '0' || key[0] > '9')
  {
    return -1;
  }
  return key[0] == '0' ? 9 : key[0] - '1';
}

bool IsCameraKey(const char* keysym)
{
  const std::string key = KeyName(keysym);
  return BindingOf(key) >= 0 || CommandOf(key) != KeyCommand::None;
}

const char* HelpText()
{
  return "Physical camera\n"
         "W/S  forward/back     A/D  left/right     R/F  up/down\n"
         "Arrows  yaw and pitch     Q/E  roll\n"
         "Shift  push harder     Space (held)  brake\n"
         "1 velocity  2 acceleration  3 position  4 walk  5 flying-vehicle\n"
         "6 tripod  7 dolly  8 rail  9 explore  0 inspect\n"
         "Mouse: left drag turn, right drag forward/back, middle drag pan,\n"
         "wheel push     T  next target     Home  reset view     H/F1  this help     Esc  quit";
}
} // namespace physcam
