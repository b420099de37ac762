// SPDX-License-Identifier: BSD-3-Clause
/**
 * The input pipeline of 6-DOF devices, as small pure functions (no VTK, no
 * state): raw counts in the device's frame to normalized axes in the camera
 * frame, each within [-1, 1]:
 *
 *   normalize (and clamp) -> dead zone -> axis map and inversion ->
 *   sensitivity and response curve -> dominant axis (optional)
 *
 * The style then scales the axes by its maximum force and torque. Axes are
 * ordered translation x, y, z, then rotation x, y, z.
 */
#ifndef PhysCamInputPipeline_h
#define PhysCamInputPipeline_h

#include "PhysCamDeviceProtocols.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace physcam
{
namespace devices
{

using Axes = std::array<double, 6>;

/// Raw counts over full scale (translation and rotation each), clamped to [-1, 1].
Axes Normalize(const RawAxes& raw, double translationFullScale, double rotationFullScale);

/// |v| <= zone gives 0; beyond, the rest rescaled so that 1 stays 1 (no jump at the edge).
double DeadZone(double v, double zone);
Axes DeadZone(const Axes& a, const Axes& zones);

/**
 * From the device's frame to the camera frame (x right, y up, z toward the
 * viewer). HID: T = (x, -z, y), R = (rx, -rz, ry); serial Spaceball and
 * spacenavd: z and rz negated; Magellan: as it is.
 */
Axes ToCameraFrame(const Axes& a, DeviceFrame frame);

/// The user's own axis inversions (true: negated).
Axes Invert(const Axes& a, const std::array<bool, 6>& inverted);

/// sensitivity·sign(v)·|v|^exponent, clamped to [-1, 1]; exponent >= 1 gives
/// finer control near rest.
double Response(double v, double sensitivity, double exponent);
Axes Response(const Axes& a, const Axes& sensitivity, const Axes& exponent);

/// Keeps only the axis of largest magnitude (against cross-talk), all others 0.
Axes DominantAxis(const Axes& a);

/// The settings of the pipeline, per axis.
struct PipelineSettings
{
  double TranslationFullScale = HidFullScale;
  double RotationFullScale = HidFullScale;
  DeviceFrame Frame = DeviceFrame::Hid;
  Axes DeadZones{ 0.03, 0.03, 0.03, 0.03, 0.03, 0.03 };
  std::array<bool, 6> Inverted{};
  Axes Sensitivity{ 1, 1, 1, 1, 1, 1 };
  Axes Exponent{ 1.5, 1.5, 1.5, 1.5, 1.5, 1.5 };
  bool Dominant = false;

  /// The ranges, the one place that states them (the device's setters check through Validate).
  static constexpr double MaxDeadZone = 0.9;
  static constexpr double MaxSensitivity = 100.0;
  static constexpr double MinExponent = 0.1;
  static constexpr double MaxExponent = 10.0;

  /// "" or what is out of range (full scales > 0, dead zones in [0, MaxDeadZone],
  /// sensitivities in [0, MaxSensitivity], exponents in [MinExponent, MaxExponent], all finite).
  std::string Validate() const;
};

/// The whole pipeline.
Axes Process(const RawAxes& raw, const PipelineSettings& settings);

//------------------------------------------------------------------------------
/// One sample of a recorded session: when, the axes after the pipeline, the buttons.
struct SessionSample
{
  double Time = 0.0; ///< s since the start of the recording
  Axes Values{};
  std::uint32_t Buttons = 0;
};

/**
 * The session file, a text format: a first line "physcam-session 1", lines
 * starting with # are comments, then one sample a line,
 *   time tx ty tz rx ry rz buttons
 * time in seconds (non-decreasing, at most MaxSessionSeconds), axes in [-1, 1] written with 17
 * significant digits (so a replay is bit for bit), buttons as hexadecimal.
 */
std::string FormatSessionHeader(const std::string& comment);
/// The latest time a session may have, s (eleven and a half days).
constexpr double MaxSessionSeconds = 1e6;
std::string FormatSessionSample(const SessionSample& sample);

/**
 * Reads a session from text. Returns "" or an error naming the line and what
 * is wrong with it (then samples is left empty).
 */
std::string ParseSession(const std::string& text, std::vector<SessionSample>& samples);

} // namespace devices
} // namespace physcam

#endif
