// SPDX-License-Identifier: BSD-3-Clause
// The decoders against every test vector of Documentation/DEVICES.md, round trips through
// the encoders, refused input, the device table, the pipeline stages and the
// session file.
#include "PhysCamDeviceProfile.h"
#include "PhysCamDeviceProtocols.h"
#include "PhysCamInputPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace physcam::devices;

namespace
{
std::vector<std::uint8_t> Bytes(std::initializer_list<int> values)
{
  std::vector<std::uint8_t> b;
  for (int v : values)
  {
    b.push_back(static_cast<std::uint8_t>(v));
  }
  return b;
}

std::vector<SerialEvent> FeedAll(SpaceballDecoder& d, const std::vector<std::uint8_t>& bytes)
{
  std::vector<SerialEvent> events;
  for (std::uint8_t b : bytes)
  {
    SerialEvent e = d.Feed(b);
    if (e.Type != SerialEvent::Kind::None)
    {
      events.push_back(e);
    }
  }
  return events;
}

std::vector<SerialEvent> FeedAll(MagellanDecoder& d, const std::string& text)
{
  std::vector<SerialEvent> events;
  for (char c : text)
  {
    SerialEvent e = d.Feed(static_cast<std::uint8_t>(c));
    if (e.Type != SerialEvent::Kind::None)
    {
      events.push_back(e);
    }
  }
  return events;
}
} // namespace

//------------------------------------------------------------------------------
// Vectors 1-3: SpaceNavigator captures (split reports, buttons).
TEST(HidDecoder, Vector1To3SplitReportsAndButtons)
{
  HidDecoder d;
  const auto t = Bytes({ 0x01, 0x76, 0x00, 0x00, 0x00, 0xFA, 0xFF });
  ASSERT_EQ(d.Decode(t.data(), t.size()), HidReport::Translation);
  EXPECT_EQ(d.GetAxes()[0], 118);
  EXPECT_EQ(d.GetAxes()[1], 0);
  EXPECT_EQ(d.GetAxes()[2], -6);
  const auto r = Bytes({ 0x02, 0x00, 0x00, 0xE2, 0xFF, 0x00, 0x00 });
  ASSERT_EQ(d.Decode(r.data(), r.size()), HidReport::Rotation);
  EXPECT_EQ(d.GetAxes()[3], 0);
  EXPECT_EQ(d.GetAxes()[4], -30);
  EXPECT_EQ(d.GetAxes()[5], 0);
  EXPECT_EQ(d.GetAxes()[0], 118) << "a rotation report keeps the translation";
  const auto b1 = Bytes({ 0x03, 0x01, 0x00 });
  ASSERT_EQ(d.Decode(b1.data(), b1.size()), HidReport::Buttons);
  EXPECT_EQ(d.GetButtons(), 1u);
  const auto b2 = Bytes({ 0x03, 0x03, 0x00 });
  d.Decode(b2.data(), b2.size());
  EXPECT_EQ(d.GetButtons(), 3u);
  const auto b0 = Bytes({ 0x03, 0x00, 0x00 });
  d.Decode(b0.data(), b0.size());
  EXPECT_EQ(d.GetButtons(), 0u);
}

// Vector 4: a 13-byte combined report, and its camera frame T = (350, 0, -350),
// R = (10, -100, -10). Vector 5: at rest. Vector 6: clamping to ±512 (500 stays).
TEST(HidDecoder, Vector4To6Combined)
{
  HidDecoder d;
  const auto m =
    Bytes({ 0x01, 0x5E, 0x01, 0xA2, 0xFE, 0x00, 0x00, 0x0A, 0x00, 0xF6, 0xFF, 0x64, 0x00 });
  ASSERT_EQ(d.Decode(m.data(), m.size()), HidReport::Motion);
  const RawAxes expected = { 350, -350, 0, 10, -10, 100 };
  EXPECT_EQ(d.GetAxes(), expected);
  const Axes camera = ToCameraFrame(Normalize(d.GetAxes(), 350, 350), DeviceFrame::Hid);
  const Axes cameraExpected = { 1.0, 0.0, -1.0, 10.0 / 350, -100.0 / 350, -10.0 / 350 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_DOUBLE_EQ(camera[i], cameraExpected[i]) << i;
  }
  std::vector<std::uint8_t> rest(13, 0);
  rest[0] = 0x01;
  d.Decode(rest.data(), rest.size());
  EXPECT_EQ(d.GetAxes(), RawAxes{});
  const auto big = Bytes({ 0x01, 0xF4, 0x01, 0x00, 0x00, 0x00, 0x00 });
  d.Decode(big.data(), big.size());
  EXPECT_EQ(d.GetAxes()[0], 500);
  const auto huge = Bytes({ 0x01, 0xFF, 0x7F, 0x00, 0x80, 0x00, 0x00 });
  d.Decode(huge.data(), huge.size());
  EXPECT_EQ(d.GetAxes()[0], 512);
  EXPECT_EQ(d.GetAxes()[1], -512);
}

TEST(HidDecoder, RefusesBadReportsAndKeepsState)
{
  HidDecoder d;
  const auto good = EncodeHidCombined({ 1, 2, 3, 4, 5, 6 });
  d.Decode(good.data(), good.size());
  struct Case
  {
    std::vector<std::uint8_t> Bytes;
    const char* Words;
  };
  const Case cases[] = {
    { {}, "empty" },
    { Bytes({ 0x01, 0x10, 0x00 }), "truncated motion" },
    { Bytes({ 0x02, 0x10 }), "truncated rotation" },
    { Bytes({ 0x03 }), "without buttons" },
    { Bytes({ 0x17 }), "truncated battery" },
    { Bytes({ 0x42, 1, 2, 3, 4, 5, 6 }), "unknown report id 66" },
  };
  for (const Case& c : cases)
  {
    EXPECT_EQ(d.Decode(c.Bytes.data(), c.Bytes.size()), HidReport::Refused) << c.Words;
    EXPECT_NE(d.GetError().find(c.Words), std::string::npos) << d.GetError();
    EXPECT_EQ(d.GetAxes(), (RawAxes{ 1, 2, 3, 4, 5, 6 }));
  }
  // Windows pads to the longest report: the trailing bytes are ignored.
  auto padded = EncodeHidTranslation({ 7, 8, 9, 0, 0, 0 });
  padded.resize(13 - 1, 0xEE);
  EXPECT_EQ(d.Decode(padded.data(), padded.size()), HidReport::Translation);
  EXPECT_EQ(d.GetAxes()[2], 9);
  const auto battery = Bytes({ 0x17, 87, 0 });
  EXPECT_EQ(d.Decode(battery.data(), battery.size()), HidReport::Battery);
  EXPECT_EQ(d.GetBatteryPercent(), 87);
}

TEST(HidDecoder, RoundTrips)
{
  std::mt19937 random(1);
  std::uniform_int_distribution<int> value(-512, 512);
  for (int n = 0; n < 500; ++n)
  {
    RawAxes a;
    for (int& v : a)
    {
      v = value(random);
    }
    HidDecoder combined;
    const auto c = EncodeHidCombined(a);
    combined.Decode(c.data(), c.size());
    EXPECT_EQ(combined.GetAxes(), a);
    HidDecoder split;
    const auto t = EncodeHidTranslation(a);
    const auto r = EncodeHidRotation(a);
    split.Decode(t.data(), t.size());
    split.Decode(r.data(), r.size());
    EXPECT_EQ(split.GetAxes(), a);
    const std::uint32_t buttons = static_cast<std::uint32_t>(random());
    const auto b = EncodeHidButtons(buttons, 4);
    split.Decode(b.data(), b.size());
    EXPECT_EQ(split.GetButtons(), buttons);
  }
}

TEST(DeviceTable, KnownModelsAndBlacklist)
{
  const UsbDevice* navigator = FindUsbDevice(0x046d, 0xc626);
  ASSERT_NE(navigator, nullptr);
  EXPECT_STREQ(navigator->Model, "SpaceNavigator");
  EXPECT_EQ(navigator->Layout, ReportLayout::Split);
  ASSERT_GE(navigator->Buttons.size(), 2u);
  EXPECT_STREQ(navigator->Buttons[1], "Right");
  const UsbDevice* pro = FindUsbDevice(0x256f, 0xc632);
  ASSERT_NE(pro, nullptr);
  EXPECT_EQ(pro->Layout, ReportLayout::Combined);
  EXPECT_STREQ(pro->Buttons[26], "Lock");
  EXPECT_STREQ(pro->Buttons[12], "1");
  EXPECT_EQ(FindUsbDevice(0x256f, 0xc635)->Layout, ReportLayout::Either);
  EXPECT_EQ(FindUsbDevice(0x256f, 0xc650), nullptr);
  EXPECT_TRUE(IsBlacklisted(0x256f, 0xc650));
  EXPECT_TRUE(IsBlacklisted(0x256f, 0xc668));
  EXPECT_FALSE(IsBlacklisted(0x256f, 0xc62e));
  EXPECT_FALSE(IsBlacklisted(0x046d, 0xc650));
  EXPECT_EQ(UsbDevices().size(), 20u);
}

//------------------------------------------------------------------------------
// Vector 7: a D packet exercising all three escapes.
TEST(SpaceballDecoder, Vector7Escapes)
{
  SpaceballDecoder d;
  const auto bytes = Bytes({ 0x44, 0x00, 0x10, 0x00, 0x64, 0xFF, 0x9C, 0x00, 0x00, 0x00, 0x5E, 0x4D,
    0x00, 0x5E, 0x51, 0x00, 0x5E, 0x53, 0x0D });
  const auto events = FeedAll(d, bytes);
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].Type, SerialEvent::Kind::Motion);
  EXPECT_DOUBLE_EQ(events[0].PeriodMs, 1.0);
  EXPECT_EQ(events[0].Axes, (RawAxes{ 100, -100, 0, 13, 17, 19 }));
}

TEST(SpaceballDecoder, ButtonsBannersAndModels)
{
  SpaceballDecoder d;
  // K packet: b1 bits 0-3 are buttons 0-3, b0 bits 0-2 buttons 4-6, b0 bit 4 button 7.
  auto events = FeedAll(d, Bytes({ 'K', 0x15, 0x05, '\r' }));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Type, SerialEvent::Kind::Buttons);
  EXPECT_EQ(events[0].Buttons, 0x05u | (0x05u << 4) | (1u << 7));
  // A '.' packet (4000FLX) for buttons 0-11; after it, K packets are ignored.
  const auto dot = EncodeSpaceballButtons4000(0xABFu);
  events = FeedAll(d, dot);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Buttons, 0xABFu);
  EXPECT_TRUE(FeedAll(d, Bytes({ 'K', 0x01, 0x01, '\r' })).empty());

  const std::string banner = "@1 Spaceball alive and well after a reset.\r"
                             "@2 Firmware version 2.43 created on 25-Feb-1999.\r";
  events = FeedAll(d, std::vector<std::uint8_t>(banner.begin(), banner.end()));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].Type, SerialEvent::Kind::Banner);
  EXPECT_EQ(SpaceballModelFromBanner(events[1].Text), SpaceballModel::Spaceball4000FLX);
  EXPECT_EQ(SpaceballModelFromBanner("@2 Firmware version 2.62"), SpaceballModel::Spaceball3003);
  EXPECT_EQ(SpaceballModelFromBanner("@2 Firmware version 2.10"), SpaceballModel::Spaceball2003);
  EXPECT_EQ(SpaceballModelFromBanner("@1 Spaceball alive"), SpaceballModel::Unknown);
  EXPECT_STREQ(SpaceballModelName(SpaceballModel::Spaceball4000FLX), "Spaceball 4000FLX");
}

TEST(SpaceballDecoder, RoundTripsAndRefusals)
{
  SpaceballDecoder d;
  std::mt19937 random(2);
  std::uniform_int_distribution<int> value(-32768, 32767);
  for (int n = 0; n < 500; ++n)
  {
    RawAxes a;
    for (int& v : a)
    {
      v = value(random);
    }
    const auto events = FeedAll(d, EncodeSpaceballMotion(a, n * 7));
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].Axes, a);
    EXPECT_DOUBLE_EQ(events[0].PeriodMs, n * 7 / 16.0);
  }
  auto events = FeedAll(d, Bytes({ 'D', 1, 2, 3, '\r' }));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Type, SerialEvent::Kind::Error);
  EXPECT_NE(events[0].Text.find("truncated"), std::string::npos);
  std::vector<std::uint8_t> flood(500, 'x');
  flood.push_back('\r');
  events = FeedAll(d, flood);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].Text.find("longer than"), std::string::npos);
  events = FeedAll(d, Bytes({ 'Z', 'q', '\r', 'E', '\r', '?', '\r' }));
  ASSERT_EQ(events.size(), 3u);
  EXPECT_NE(events[0].Text.find("malformed"), std::string::npos);
  EXPECT_NE(events[1].Text.find("error"), std::string::npos);
  EXPECT_NE(events[2].Text.find("command"), std::string::npos);
  // After garbage the stream resynchronizes at the next CR.
  events = FeedAll(d, EncodeSpaceballMotion({ 1, 2, 3, 4, 5, 6 }, 16));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Axes, (RawAxes{ 1, 2, 3, 4, 5, 6 }));
}

//------------------------------------------------------------------------------
// Vector 8: a Magellan motion packet.
TEST(MagellanDecoder, Vector8)
{
  MagellanDecoder d;
  const auto events = FeedAll(d, "dH06DG?9<H000H000H000H000\r");
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].Type, SerialEvent::Kind::Motion);
  EXPECT_EQ(events[0].Axes, (RawAxes{ 100, -100, 0, 0, 0, 0 }));
}

TEST(MagellanDecoder, RoundTripsButtonsAndRefusals)
{
  MagellanDecoder d;
  std::mt19937 random(3);
  std::uniform_int_distribution<int> value(-32768, 32767);
  for (int n = 0; n < 500; ++n)
  {
    RawAxes a;
    for (int& v : a)
    {
      v = value(random);
    }
    const auto bytes = EncodeMagellanMotion(a);
    const auto events = FeedAll(d, std::string(bytes.begin(), bytes.end()));
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].Axes, a);
    const std::uint32_t buttons = static_cast<std::uint32_t>(random()) & 0xFFF;
    const auto b = EncodeMagellanButtons(buttons);
    const auto be = FeedAll(d, std::string(b.begin(), b.end()));
    ASSERT_EQ(be.size(), 1u);
    EXPECT_EQ(be[0].Buttons, buttons);
  }
  auto events = FeedAll(d, "vMagellan Version 6.70 3Dconnexion GmbH 05/11/00\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Type, SerialEvent::Kind::Banner);
  events = FeedAll(d, "dH06D\rdH06DG?9<H000H000H000H00x\rkAAAA\re\rm3\r");
  ASSERT_EQ(events.size(), 4u);
  EXPECT_NE(events[0].Text.find("characters (25 expected)"), std::string::npos);
  EXPECT_NE(events[1].Text.find("not a nibble"), std::string::npos);
  EXPECT_NE(events[2].Text.find("button packet"), std::string::npos);
  EXPECT_NE(events[3].Text.find("error"), std::string::npos);
  events = FeedAll(d, std::string(300, 'd') + "\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].Text.find("longer than"), std::string::npos);
}

//------------------------------------------------------------------------------
TEST(Pipeline, Stages)
{
  EXPECT_EQ(DeadZone(0.02, 0.05), 0.0);
  EXPECT_EQ(DeadZone(-0.05, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(DeadZone(0.525, 0.05), 0.5);
  EXPECT_DOUBLE_EQ(DeadZone(-1.0, 0.05), -1.0);
  EXPECT_DOUBLE_EQ(Response(0.5, 1.0, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(Response(-0.5, 2.0, 1.0), -1.0);
  EXPECT_DOUBLE_EQ(Response(-0.9, 3.0, 1.0), -1.0); // clamped
  const Axes a = { 0.1, -0.7, 0.3, 0.2, 0.0, -0.1 };
  const Axes dominant = DominantAxis(a);
  EXPECT_EQ(dominant, (Axes{ 0.0, -0.7, 0.0, 0.0, 0.0, 0.0 }));
  EXPECT_EQ(Invert(a, { true, false, false, false, false, true })[5], 0.1);
  const Axes sb = ToCameraFrame({ 1, 2, 3, 4, 5, 6 }, DeviceFrame::Spaceball);
  EXPECT_EQ(sb, (Axes{ 1, 2, -3, 4, 5, -6 }));
  EXPECT_EQ(ToCameraFrame({ 1, 2, 3, 4, 5, 6 }, DeviceFrame::Magellan), (Axes{ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(ToCameraFrame({ 1, 2, 3, 4, 5, 6 }, DeviceFrame::Hid), (Axes{ 1, -3, 2, 4, -6, 5 }));
  const Axes n = Normalize({ 700, -175, 0, 350, 0, -1000 }, 350, 350);
  EXPECT_EQ(n, (Axes{ 1.0, -0.5, 0.0, 1.0, 0.0, -1.0 }));
}

// The whole pipeline: pushing the puck forward (HID +y, toward the user is
// +y, so forward is -y) moves the camera forward (-z); every output is within
// [-1, 1] whatever the input.
TEST(Pipeline, ProcessAndSettings)
{
  PipelineSettings s;
  s.DeadZones.fill(0.0);
  s.Exponent.fill(1.0);
  const Axes forward = Process({ 0, -350, 0, 0, 0, 0 }, s);
  EXPECT_DOUBLE_EQ(forward[2], -1.0);
  EXPECT_EQ(forward[0], 0.0);
  std::mt19937 random(4);
  std::uniform_int_distribution<int> any(-40000, 40000);
  PipelineSettings loud;
  loud.Sensitivity.fill(50.0);
  for (int k = 0; k < 1000; ++k)
  {
    RawAxes raw;
    for (int& v : raw)
    {
      v = any(random);
    }
    for (double v : Process(raw, loud))
    {
      ASSERT_TRUE(v >= -1.0 && v <= 1.0);
    }
  }
  EXPECT_EQ(s.Validate(), "");
  PipelineSettings bad = s;
  bad.DeadZones[2] = 1.0;
  EXPECT_NE(bad.Validate().find("DeadZone[2]"), std::string::npos);
  bad.DeadZones[2] = 0.95; // beyond MaxDeadZone, as the device's setter says
  EXPECT_NE(bad.Validate().find("DeadZone[2]"), std::string::npos);
  bad = s;
  bad.Exponent[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(bad.Validate().find("Exponent[0]"), std::string::npos);
  bad = s;
  bad.TranslationFullScale = 0.0;
  EXPECT_NE(bad.Validate().find("TranslationFullScale"), std::string::npos);
}

//------------------------------------------------------------------------------
TEST(SessionFile, RoundTripBitForBit)
{
  std::string text = FormatSessionHeader("a test");
  std::vector<SessionSample> written;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double t = 0.0;
  for (int n = 0; n < 200; ++n)
  {
    SessionSample s;
    t += 0.008 + 0.001 * u(random);
    s.Time = t;
    for (double& v : s.Values)
    {
      v = u(random);
    }
    s.Buttons = static_cast<std::uint32_t>(random());
    written.push_back(s);
    text += FormatSessionSample(s);
  }
  std::vector<SessionSample> read;
  ASSERT_EQ(ParseSession(text, read), "");
  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i)
  {
    EXPECT_EQ(read[i].Time, written[i].Time);
    EXPECT_EQ(read[i].Values, written[i].Values);
    EXPECT_EQ(read[i].Buttons, written[i].Buttons);
  }
}

TEST(SessionFile, ErrorsNameTheLine)
{
  const std::string header = "physcam-session 1\n# comment\n";
  const std::string good = "0.5 0 0 -1 0 0 0 1\n";
  struct Case
  {
    std::string Text;
    const char* Words;
  };
  const Case cases[] = {
    { "", "line 1" },
    { "hello\n", "line 1: the file does not start" },
    { header + good + "0.25 0 0 0 0 0 0 0\n", "line 4: the time" },
    { header + "x 0 0 0 0 0 0 0\n", "line 3: the time is not" },
    { header + "1 0 0 nan 0 0 0 0\n", "line 3: axis 2" },
    { header + "1 0 0 0 0 2 0 0\n", "line 3: axis 4 = 2" },
    { header + "1 0 0 0 0 0 0\n", "line 3: the buttons" },
    { header + "1 0 0 0 0 0 0 1ffffffff\n", "line 3: the buttons" },
    { header + "1 0 0 0 0 0 0 3 extra\n", "line 3: unexpected text" },
    { header + "-1 0 0 0 0 0 0 3\n", "line 3: the time -1" },
  };
  for (const Case& c : cases)
  {
    std::vector<SessionSample> samples(3);
    const std::string error = ParseSession(c.Text, samples);
    EXPECT_NE(error.find(c.Words), std::string::npos) << "'" << error << "' for: " << c.Text;
    EXPECT_TRUE(samples.empty());
  }
}

//------------------------------------------------------------------------------
// Forces in newtons: counts over counts per newton, every setting per axis.
TEST(Pipeline, NewtonsFromCountsAxisByAxis)
{
  DeviceIdentity pro;
  pro.VendorId = 0x046d;
  pro.ProductId = 0xc62b;
  pro.Model = "SpaceMouse Pro";
  PipelineSettings hid; // the HID frame and full scales
  PipelineSettings s = ModelProfile(pro, hid).Settings;
  s.DeadZones.fill(0.0);
  // The data sheet's full deflection: 350 counts is 7.4 N sideways and back
  // (camera x, z), 11.0 N pressing down (camera -y), 0.171 N·m of torque.
  // HID +x right, +y toward the user (camera +z), +z down (camera -y).
  Axes f = ProcessForces({ 350, 350, 350, 350, 0, 0 }, s);
  EXPECT_NEAR(f[0], 7.4, 1e-12);
  EXPECT_NEAR(f[2], 7.4, 1e-12);
  EXPECT_NEAR(f[1], -11.0, 1e-12);
  EXPECT_NEAR(f[3], 0.171, 1e-15);
  // Linear by default: half the counts, half the force; a full push (7.4 N)
  // is a fraction 1, the vertical full deflection more than one, clamped.
  EXPECT_NEAR(ProcessForces({ 175, 0, 0, 0, 0, 0 }, s)[0], 3.7, 1e-12);
  const Axes fractions = Process({ 175, 0, 350, 0, 0, 0 }, s);
  EXPECT_NEAR(fractions[0], 0.5, 1e-12);
  EXPECT_EQ(fractions[1], -1.0);

  // Each axis on its own: rest offset, dead zone, on/off, inversion,
  // sensitivity and curve, counts per newton.
  PipelineSettings one = s;
  one.RestOffset[0] = 10.0;     // x reads 10 at rest
  one.DeadZones[2] = 0.1;       // z: 35 counts of dead zone
  one.Enabled[1] = false;       // y off
  one.Inverted[3] = true;       // rx inverted
  one.Sensitivity[4] = 2.0;     // ry twice as sensitive
  one.Exponent[5] = 2.0;        // rz squared
  one.CountsPerUnit[0] = 100.0; // x: 100 counts per newton
  // HID raw (x, y, z, rx, ry, rz) -> camera (x, -z, y, rx, -rz, ry).
  f = ProcessForces({ 210, 70, 350, 175, -175, 175 }, one);
  EXPECT_NEAR(f[0], 2.0, 1e-12);                            // (210 - 10) / 100
  EXPECT_NEAR(f[2], (70.0 / 350 - 0.1) / 0.9 * 7.4, 1e-12); // rescaled past the zone
  EXPECT_EQ(f[1], 0.0);                                     // off
  EXPECT_NEAR(f[3], -0.5 * 0.171, 1e-15);                   // inverted
  EXPECT_NEAR(f[4], -2.0 * 0.5 * 0.171, 1e-15);             // camera ry = -raw rz: twice -0.5
  EXPECT_NEAR(f[5], -0.25 * 0.171, 1e-15);                  // camera rz = raw ry: (-0.5)², signed
  // A dead zone, sensitivity or exponent out of range is named.
  PipelineSettings bad = s;
  bad.CountsPerUnit[4] = -1.0;
  EXPECT_NE(bad.Validate().find("CountsPerUnit[4]"), std::string::npos);
  bad = s;
  bad.RestOffset[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(bad.Validate().find("RestOffset[1]"), std::string::npos);
}

// Two devices of different counts per newton (and frames and full scales)
// give the same forces for the same push: with a zero dead zone and the
// linear curve, force = counts / counts per newton on each.
TEST(Pipeline, TwoDevicesOneForce)
{
  PipelineSettings ball;
  ball.Frame = DeviceFrame::Spaceball;
  ball.TranslationFullScale = 8000;
  ball.RotationFullScale = 1600;
  ball.CountsPerUnit = { 1000, 1000, 1000, 20000, 20000, 20000 };
  ball.DeadZones.fill(0.0);
  PipelineSettings mouse;
  mouse.CountsPerUnit = { 50, 50, 50, 2000, 2000, 2000 };
  mouse.DeadZones.fill(0.0);
  // 2.5 N right, 1.5 N forward (camera -z), 0.05 N·m about up (camera +y).
  // Spaceball frame: camera (x, y, -z); HID: camera (x, -z, y), (rx, -rz, ry).
  const Axes a = ProcessForces({ 2500, 0, 1500, 0, 1000, 0 }, ball);
  const Axes b = ProcessForces({ 125, -75, 0, 0, 0, -100 }, mouse);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(a[i], b[i], 1e-15) << AxisName(i);
  }
  EXPECT_NEAR(a[0], 2.5, 1e-15);
  EXPECT_NEAR(a[2], -1.5, 1e-15);
  EXPECT_NEAR(a[4], 0.05, 1e-15);
}

//------------------------------------------------------------------------------
namespace
{
DeviceProfile SampleProfile()
{
  DeviceProfile p;
  p.Device.VendorId = 0x256f;
  p.Device.ProductId = 0xc631;
  p.Device.Serial = "A7 0x9/Z";
  p.Device.Model = "SpaceMouse Pro Wireless";
  p.Source = "calibrated 2026-12-24: ty 31.8 counts/N under 500 g";
  PipelineSettings& s = p.Settings;
  s.CountsPerUnit = { 47.3, 31.801889534142649, 0.0, 2046.7836257309941, 1e-3, 1e9 };
  s.RestOffset = { 3.0, -5.5, 1.0 / 3.0, 0.0, -1e6, 1e6 };
  s.DeadZones = { 0.0, 0.9, 0.03, 0.1 / 3.0, 0.5, 1e-17 };
  s.Sensitivity = { 0.0, 100.0, 1.0, 2.5, 1.0 / 7.0, 1.0 };
  s.Exponent = { 0.1, 10.0, 1.0, 1.5, 2.0, 1.0 };
  s.Inverted = { true, false, true, false, false, true };
  s.Enabled = { true, true, false, true, false, true };
  s.Dominant = true;
  return p;
}
} // namespace

TEST(Profile, FormatAndParseRoundTripBitForBit)
{
  const DeviceProfile p = SampleProfile();
  const std::string text = FormatProfile(p);
  DeviceProfile q;
  ASSERT_EQ(ParseProfile(text, q), "");
  EXPECT_EQ(FormatProfile(q), text);
  EXPECT_EQ(q.Device.Serial, p.Device.Serial);
  EXPECT_TRUE(q.Device.Same(p.Device));
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(q.Settings.CountsPerUnit[i], p.Settings.CountsPerUnit[i]);
    EXPECT_EQ(q.Settings.RestOffset[i], p.Settings.RestOffset[i]);
    EXPECT_EQ(q.Settings.DeadZones[i], p.Settings.DeadZones[i]);
    EXPECT_EQ(q.Settings.Sensitivity[i], p.Settings.Sensitivity[i]);
    EXPECT_EQ(q.Settings.Exponent[i], p.Settings.Exponent[i]);
    EXPECT_EQ(q.Settings.Inverted[i], p.Settings.Inverted[i]);
    EXPECT_EQ(q.Settings.Enabled[i], p.Settings.Enabled[i]);
  }
  EXPECT_TRUE(q.Settings.Dominant);
  EXPECT_EQ(q.Source, p.Source);
  // The file name keeps only letters, digits and dashes of the serial.
  EXPECT_EQ(p.Device.FileName(), "256f-c631-a7-0x9-z.profile");
  DeviceIdentity ball;
  ball.Model = "Spaceball 4000FLX";
  EXPECT_EQ(ball.FileName(), "spaceball-4000flx.profile");
  // A line left out keeps the value the profile had (the model's).
  DeviceProfile partial = SampleProfile();
  ASSERT_EQ(ParseProfile("physcam-device-profile 1\ndevice 256f c631 A7 0x9/Z\n"
                         "sensitivity 1 1 1 1 1 1\n",
              partial),
    "");
  EXPECT_EQ(partial.Settings.DeadZones[1], 0.9);
  EXPECT_EQ(partial.Settings.Sensitivity[1], 1.0);
}

// Corrupt, foreign and future profiles are refused by name, and the profile
// given is left as it was.
TEST(Profile, CorruptForeignAndFutureProfilesAreRefusedByName)
{
  const DeviceProfile original = SampleProfile();
  const std::string good = FormatProfile(original);
  auto refused = [&](const std::string& text, const std::string& expected)
  {
    DeviceProfile p = original;
    const std::string error = ParseProfile(text, p);
    EXPECT_NE(error.find(expected), std::string::npos) << "'" << error << "' for:\n" << text;
    EXPECT_EQ(FormatProfile(p), good) << "a refused profile changes nothing";
  };
  auto replace = [&good](const std::string& from, const std::string& to)
  {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  refused("", "empty");
  refused("hello\n", "not a device profile");
  refused(std::string("\x7f"
                      "ELF\x02\x01\x01\0\0\0",
            10),
    "not a device profile");
  refused(replace("physcam-device-profile 1", "physcam-device-profile 2"),
    "format 2, from a newer PhysCam: this one reads format 1");
  refused(
    replace("physcam-device-profile 1", "physcam-device-profile one"), "not a version number");
  refused(replace("dead-zone 0 ", "dead-zone 0.95 "), "line 8: dead-zone: DeadZone[0]");
  refused(replace("sensitivity 0 ", "sensitivity nan "), "line 9: sensitivity needs six");
  refused(replace("exponent 0.10000000000000001 ", "exponent 1e999 "), "exponent needs six");
  refused(replace("inverted 1 0 1 0 0 1", "inverted 1 0 1 0 0"), "rz is not one");
  refused(replace("inverted 1 0 1 0 0 1", "inverted 1 0 2 0 0 1"), "inverted of tz is 0 or 1");
  refused(replace("enabled 1 1 0 1 0 1", "enabled 1 1 0 1 0 1 1"), "more than six values");
  refused(replace("dominant 1", "dominant yes"), "dominant is 0 or 1");
  refused(good + "colour red\n", "unknown key 'colour'");
  refused(good + "dead-zone 0 0 0 0 0 0\n", "'dead-zone' is given twice");
  refused(replace("device 256f c631 A7 0x9/Z\n", ""), "names no device");
  refused(replace("device 256f c631", "device 256g c631"), "hexadecimal ids");
  refused(replace("model SpaceMouse Pro Wireless", "model Space\x01Mouse"), "printable text");
  refused(good + std::string(70000, '#'), "more than the 64 KiB");

  // Another device's profile: named, both devices.
  DeviceIdentity other;
  other.VendorId = 0x046d;
  other.ProductId = 0xc626;
  other.Model = "SpaceNavigator";
  const std::string mismatch = ProfileMismatch(original, other);
  EXPECT_NE(mismatch.find("SpaceMouse Pro Wireless 256f:c631 serial A7 0x9/Z"), std::string::npos)
    << mismatch;
  EXPECT_NE(mismatch.find("not SpaceNavigator 046d:c626"), std::string::npos) << mismatch;
  DeviceIdentity sameButSerial = original.Device;
  sameButSerial.Serial = "B8";
  EXPECT_NE(ProfileMismatch(original, sameButSerial), "");
  EXPECT_EQ(ProfileMismatch(original, original.Device), "");
}

//------------------------------------------------------------------------------
// A rest session and a known-load session generated from known values: the
// calibration gives them back. The rest: offset b and integer noise drawn
// uniformly from [-a, a] (its extremes are drawn in 800 samples with
// certainty but for (1 - 1/(2a+1))^800 < 1e-20 each); the offset is the
// middle of the range read (b) and the noise half its width (a); the dead
// zone DeadZoneMargin·a / full scale. The load: m grams press ty down with
// m/1000·g N; the counts move by -round(k·m/1000·g) at k counts per newton,
// so k comes back within the rounding, 0.5 / (k·m/1000·g) = 0.3 % here.
TEST(Calibration, RestAndKnownLoadGiveTheValuesThatMadeThem)
{
  std::mt19937 random(11);
  const Axes offset = { 3, -5, 2, 1, 0, -2 };
  const int amplitude[6] = { 4, 6, 5, 3, 2, 4 };
  const double k = 31.8;
  const double grams = 500.0;
  const double newtons = grams / 1000.0 * StandardGravity;
  auto session = [&](double load)
  {
    std::vector<CountsSample> samples;
    for (int n = 0; n < 800; ++n)
    {
      CountsSample s;
      s.Time = n * 0.004;
      for (int i = 0; i < 6; ++i)
      {
        s.Counts[i] =
          offset[i] + std::uniform_int_distribution<int>(-amplitude[i], amplitude[i])(random);
      }
      s.Counts[1] -= std::round(k * load);
      samples.push_back(s);
    }
    return samples;
  };
  PipelineSettings hid;
  RestReading rest;
  ASSERT_EQ(CalibrateRest(session(0.0), hid, rest), "");
  for (int i = 0; i < 6; ++i)
  {
    const double zone = DeadZoneMargin * amplitude[i] / 350.0;
    EXPECT_NEAR(rest.DeadZone[i], zone, 0.01 * zone) << AxisName(i);
    EXPECT_NEAR(rest.Offset[i], offset[i], 0.01 * amplitude[i]) << AxisName(i);
  }
  double perNewton = 0.0;
  ASSERT_EQ(CalibrateLoad(session(newtons), rest, 1, grams, 0.0, perNewton), "");
  EXPECT_NEAR(perNewton, k, 0.01 * k);

  // A torque: the same mass on a 50 mm lever about rx.
  std::vector<CountsSample> twist = session(0.0);
  for (CountsSample& s : twist)
  {
    s.Counts[3] += std::round(2000.0 * newtons * 0.05);
  }
  double perNewtonMetre = 0.0;
  ASSERT_EQ(CalibrateLoad(twist, rest, 3, grams, 0.05, perNewtonMetre), "");
  EXPECT_NEAR(perNewtonMetre, 2000.0, 20.0);

  // Counts recordings round-trip, bit for bit.
  CountsRecording r;
  r.Device.VendorId = 0x046d;
  r.Device.ProductId = 0xc62b;
  r.Device.Serial = "S1";
  r.Device.Model = "SpaceMouse Pro";
  r.Samples = session(1.0 / 3.0);
  std::string text = FormatCountsHeader(r);
  for (const CountsSample& s : r.Samples)
  {
    text += FormatCountsSample(s);
  }
  CountsRecording back;
  ASSERT_EQ(ParseCounts(text, back), "");
  EXPECT_TRUE(back.Device.Same(r.Device));
  ASSERT_EQ(back.Samples.size(), r.Samples.size());
  EXPECT_EQ(back.Samples[17].Counts, r.Samples[17].Counts);
  EXPECT_EQ(back.Samples[17].Time, r.Samples[17].Time);
}

// Loads that are no load, sessions that are no rest, are refused by name.
TEST(Calibration, BadLoadsAndRestsAreRefusedByName)
{
  PipelineSettings hid;
  std::vector<CountsSample> still(100);
  RestReading rest;
  ASSERT_EQ(CalibrateRest(still, hid, rest), "");
  EXPECT_EQ(rest.DeadZone[0], 0.0) << "a noiseless rest needs no dead zone";
  std::vector<CountsSample> loaded = still;
  for (CountsSample& s : loaded)
  {
    s.Counts[1] = -150.0;
  }
  double k = 7.0;
  auto load = [&](double grams, int axis = 1, double lever = 0.0)
  {
    k = 7.0;
    const std::string error = CalibrateLoad(loaded, rest, axis, grams, lever, k);
    EXPECT_EQ(k, 7.0) << "a refused load leaves the counts per unit as they were";
    return error;
  };
  EXPECT_NE(load(0.0).find("a load of 0 g is not within (0, 20000] g"), std::string::npos);
  EXPECT_NE(load(-0.0).find("a load of -0 g"), std::string::npos);
  EXPECT_NE(load(-50.0).find("-50 g"), std::string::npos);
  EXPECT_NE(load(std::nan("")).find("not a number of grams"), std::string::npos);
  EXPECT_NE(load(std::numeric_limits<double>::infinity()).find("not a number"), std::string::npos);
  EXPECT_NE(load(1e9).find("a load of 1e+09 g is not within"), std::string::npos);
  EXPECT_NE(load(500.0, 3).find("needs the lever"), std::string::npos);
  EXPECT_NE(load(500.0, 6).find("not one of tx"), std::string::npos);
  EXPECT_NE(load(500.0, 0).find("the load moved tx by 0 counts"), std::string::npos)
    << "the mass is not on the axis calibrated";
  k = 0.0;
  EXPECT_EQ(CalibrateLoad(loaded, rest, 1, 500.0, 0.0, k), "");
  EXPECT_NEAR(k, 150.0 / (0.5 * StandardGravity), 1e-12);

  // An unsteady load; a rest that was touched; too few samples; NaN.
  std::vector<CountsSample> shaky = loaded;
  for (std::size_t n = 0; n < shaky.size(); n += 2)
  {
    shaky[n].Counts[1] = -60.0;
  }
  k = 0.0;
  EXPECT_NE(CalibrateLoad(shaky, rest, 1, 500.0, 0.0, k).find("not steady"), std::string::npos);
  std::vector<CountsSample> touched = still;
  touched[50].Counts[2] = 400.0;
  EXPECT_NE(CalibrateRest(touched, hid, rest).find("the cap moved during the rest reading: tz"),
    std::string::npos);
  EXPECT_NE(CalibrateRest(std::vector<CountsSample>(5), hid, rest).find("only 5 samples"),
    std::string::npos);
  std::vector<CountsSample> broken = still;
  broken[3].Counts[4] = std::nan("");
  EXPECT_NE(
    CalibrateRest(broken, hid, rest).find("ry at rest is not a finite number"), std::string::npos);
  // Recordings of counts that are not.
  CountsRecording r;
  EXPECT_NE(ParseCounts("physcam-counts 1\nfull-scale 350 350\n0 1 2 3 4 5\n", r).find("line 3"),
    std::string::npos);
  EXPECT_NE(
    ParseCounts("physcam-counts 1\n0 1 2 3 4 5 6\n", r).find("no full-scale"), std::string::npos);
  EXPECT_NE(ParseCounts("physcam-counts 1\nfull-scale 350 350\n1 0 0 0 0 0 0\n0.5 0 0 0 0 0 0\n", r)
              .find("goes backwards"),
    std::string::npos);
  EXPECT_NE(ParseCounts("physcam-counts 1\nfull-scale 0 350\n", r).find("full-scale needs"),
    std::string::npos);
}
