// SPDX-License-Identifier: BSD-3-Clause
/**
 * The physical camera's keys, once: which keys push along or turn about which
 * axis, the other key commands, and the help text that lists them. The window
 * style (vtkInteractorStylePhysicalCamera), the controller's timed key input
 * (vtkPhysicalCameraController::PressKey) and the ParaView plugin read this
 * one table. Plain C++, no VTK include. Keys are named as X keysyms name them
 * ("w", "Left", "space", "F1"); a single letter is matched without its case.
 */
#ifndef PhysCamKeyBindings_h
#define PhysCamKeyBindings_h

#include <string>

namespace physcam
{
/// A held key that pushes: the input axis (0-2 force x, y, z; 3-5 torque x, y, z) and its sign.
struct KeyBinding
{
  const char* KeySym;
  int Axis;
  double Sign;
};

/// The pushing keys: W/S, A/D, R/F, the arrows, Q/E.
constexpr int NumberOfKeyBindings = 12;
extern const KeyBinding KeyBindings[NumberOfKeyBindings];

/// A held key pushes this many times as hard while Shift is down.
constexpr double ShiftGain = 3.0;

/// The other keys, each with what it does.
enum class KeyCommand
{
  None,
  Brake,  ///< space, held
  Preset, ///< 1 ... 9, 0
  Help,   ///< h, F1
  Home,   ///< Home
  Target, ///< t: the next target (camera, light, prop, orbit) where the host offers several
  Quit    ///< Escape
};

/// A key as the table spells it: a single character lowered ("W" is "w"), other keysyms as they are.
std::string KeyName(const char* keysym);
/// The binding the key pushes with, or -1.
int BindingOf(const std::string& key);
/// The command of a key (KeyCommand::None for a pushing key or another key).
KeyCommand CommandOf(const std::string& key);
/// The preset a number key chooses (1 ... 9 the first nine, 0 the tenth), or -1.
int PresetOfKey(const std::string& key);
/// Whether the key is one of the table's (a pushing key or a command).
bool IsCameraKey(const char* keysym);
/// The help text: the keys, the mouse and the wheel.
const char* HelpText();
} // namespace physcam

#endif
