// A sensor with a binary serial output, like the Micro-Epsilon optoNCDT 1420's: 3 bytes a
// reading, each byte two marker bits (00 low, 01 middle, 10 high byte) and six data bits, an
// 18-bit code. The sensor gives the serial source its own framing (<mint/sdk/serial_framing.hpp>)
// and keeps the SDK's I/O thread, staleness and counters; the datasheet model's digital output
// decodes the code with the device's zero code and its error codes. Over a pseudo-terminal pair,
// the test playing the device. docs/sensors.md "A plugin's own serial framing" shows the same.
#include "io_test_support.hpp"
#include "pty_device.hpp"

#include <mint/sdk/serial_framing.hpp>
#include <mint/sensor_model/datasheet_sensor.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

using namespace mint;
using mint::testing::eventually;
using mint::testing::FakeDevice;
using mint::testing::report_of;

namespace {

// The framing, as a plugin author writes it: a state machine over bytes, no allocation.
class ThreeByteFraming final : public sdk::SerialFraming {
 public:
  const char* unit() const noexcept override { return "counts"; }
  sdk::FrameResult feed(std::uint8_t byte, double& value) noexcept override {
    const unsigned marker = byte >> 6u, data = byte & 0x3Fu;
    if (marker != next_) {  // out of step: a partial frame is lost; a low byte starts the next one
      const bool low = marker == 0;
      next_ = low ? 1 : 0;
      code_ = low ? data : 0;
      return sdk::FrameResult::framing_error;
    }
    code_ |= static_cast<std::uint32_t>(data) << (6u * marker);
    if (++next_ < 3) return sdk::FrameResult::incomplete;
    value = static_cast<double>(code_);
    reset();
    return sdk::FrameResult::value;
  }
  void reset() noexcept override {
    next_ = 0;
    code_ = 0;
  }

 private:
  unsigned next_ = 0;  // the marker of the byte expected next
  std::uint32_t code_ = 0;
};

constexpr sdk::SerialFramingEntry kFramings[] = {
    {"three_byte", [] { return std::unique_ptr<sdk::SerialFraming>(std::make_unique<ThreeByteFraming>()); }}};

// The device: 25 to 75 mm; code 1000 at 25 mm, 0.0002 mm a count (code 251 000 at 75 mm); its own
// codes for too near, too far and no target above the measuring codes.
constexpr sensor_model::DeviceDescription kDevice{
    .model = "three-byte laser (test)",
    .datasheet = {25.0, 75.0, 0.0, 0.0, 0.0, 0.0},
    .default_output = sensor_model::OutputKind::digital,
    .supports_voltage = false,
    .supports_digital = true,
    .digital_count_mm = 0.0002,
    .digital_max_code = (1 << 18) - 1,
    .digital_zero_code = 1000,
    .digital_zero_mm = 25.0,
    .digital_codes = {{{262075, sdk::Validity::below_range},
                       {262076, sdk::Validity::above_range},
                       {262077, sdk::Validity::above_range}}},
    .serial_framings = kFramings,
};

std::string frame(std::uint32_t code) {
  return {static_cast<char>(code & 0x3Fu), static_cast<char>(0x40u | ((code >> 6u) & 0x3Fu)),
          static_cast<char>(0x80u | ((code >> 12u) & 0x3Fu))};
}

std::string source_yaml(const std::string& port) {
  return "{ kind: serial, device: " + port + ", baud: 921600, protocol: three_byte, max_age_ms: 40 }";
}

}  // namespace

TEST(BinaryFraming, ThreeBytesMakeAnEighteenBitCodeAndResynchronise) {
  ThreeByteFraming f;
  double v = 0;
  const std::string bytes = frame(0x2ABCD);
  EXPECT_EQ(f.feed(static_cast<std::uint8_t>(bytes[0]), v), sdk::FrameResult::incomplete);
  EXPECT_EQ(f.feed(static_cast<std::uint8_t>(bytes[1]), v), sdk::FrameResult::incomplete);
  EXPECT_EQ(f.feed(static_cast<std::uint8_t>(bytes[2]), v), sdk::FrameResult::value);
  EXPECT_EQ(v, double(0x2ABCD));
  // Starting mid-frame (a middle and a high byte): two errors, then the next frame whole.
  EXPECT_EQ(f.feed(static_cast<std::uint8_t>(bytes[1]), v), sdk::FrameResult::framing_error);
  EXPECT_EQ(f.feed(static_cast<std::uint8_t>(bytes[2]), v), sdk::FrameResult::framing_error);
  sdk::FrameResult last = sdk::FrameResult::incomplete;
  for (const char c : frame(262075)) last = f.feed(static_cast<std::uint8_t>(c), v);
  EXPECT_EQ(last, sdk::FrameResult::value);
  EXPECT_EQ(v, 262075.0);
}

TEST(BinaryFraming, TheSerialSourceDeliversTheCodeAsACountsSignal) {
  FakeDevice dev;
  mint::testing::SourceContext c;
  auto s = sdk::make_source(sdk::Params::parse(source_yaml(dev.port()), "<test>"), c.ctx, kFramings);
  EXPECT_STREQ(s->signal_unit(), "counts");
  s->start();
  dev.send_continuously(frame(126000));
  sdk::SourceReading r;
  ASSERT_TRUE(eventually([&] { return s->read(0, r) == sdk::Result::ok; }));
  EXPECT_EQ(r.kind, sdk::SourceKind::signal);
  EXPECT_EQ(r.signal, 126000.0);
  dev.send_continuously(std::string(1, '\x80') + frame(2000));  // a stray high byte first
  EXPECT_TRUE(eventually([&] { return s->read(0, r) == sdk::Result::ok && r.signal == 2000.0; }));
  dev.stop_sending();
  EXPECT_TRUE(eventually([&] { return s->read(0, r) == sdk::Result::timeout && r.stale; }));
  s->stop();
  const auto rep = report_of(*s);
  EXPECT_GE(rep.numbers.at("source_lines"), 2);
  EXPECT_GE(rep.numbers.at("source_framing_errors"), 1);
  EXPECT_GE(rep.numbers.at("source_stale_reads"), 1);
}

TEST(BinaryFraming, TheDigitalOutputTakesTheZeroCodeAndTheErrorCodes) {
  const auto& d = kDevice;
  const sensor_model::DigitalScale scale{d.digital_count_mm, d.digital_max_code, d.digital_zero_code, d.digital_zero_mm,
                                         d.digital_codes};
  const sensor_model::DatasheetModel model(d.datasheet, sensor_model::digital_output(scale, 25.0, 75.0), 1);
  // code = 1000 + (mm - 25) / 0.0002
  EXPECT_NEAR(model.decode_signal(1000).distance_mm, 25.0, 1e-9);
  EXPECT_NEAR(model.decode_signal(126000).distance_mm, 50.0, 1e-9);
  EXPECT_NEAR(model.decode_signal(251000).distance_mm, 75.0, 1e-9);
  EXPECT_EQ(model.decode_signal(262075).status, sdk::Validity::below_range);
  EXPECT_EQ(model.decode_signal(262076).status, sdk::Validity::above_range);
  EXPECT_EQ(model.decode_signal(262077).status, sdk::Validity::above_range);
  EXPECT_EQ(model.decode_signal(500).status, sdk::Validity::below_range);     // below the measuring codes
  EXPECT_EQ(model.decode_signal(255000).status, sdk::Validity::above_range);  // above them
  // The model of the device sends the same codes for a true distance out of range.
  sensor_model::DatasheetModel sim(d.datasheet, sensor_model::digital_output(scale, 25.0, 75.0), 1);
  EXPECT_EQ(sim.step(10.0, 0).signal, 262075.0);
  EXPECT_EQ(sim.step(90.0, 0).signal, 262076.0);
  EXPECT_NEAR(sim.step(40.0, 0).signal, 76000.0, 1e-6);
}

TEST(BinaryFraming, ASensorWithItsOwnFramingReadsTheDeviceThroughTheSdkSource) {
  FakeDevice dev;
  mint::testing::PluginHost host;
  const sdk::Params raw = sdk::Params::parse("{ source: " + source_yaml(dev.port()) + " }", "<test>");
  const sdk::Params params =
      sdk::validate(raw, sensor_model::kDatasheetSensorParams, std::size(sensor_model::kDatasheetSensorParams));
  const sdk::CreateContext ctx{"perp.S1",  params, *host.logger, host.events, host.services, host.channels, host,
                               host.cycle, 1};
  sensor_model::DatasheetSensor sensor(ctx, kDevice);
  sensor.mount({"S1", sdk::Pose::Identity(), sdk::Pose::Identity()});
  ASSERT_EQ(sensor.activate(), sdk::Result::ok);
  auto until = [&](sdk::Validity want) {
    sdk::DistanceSample out;
    eventually([&] {
      sensor.sample(0, out);
      return out.status == want;
    });
    return out;
  };
  dev.send_continuously(frame(126000));
  EXPECT_NEAR(until(sdk::Validity::valid).distance_mm, 50.0, 1e-9);
  dev.send_continuously(frame(262075));
  EXPECT_EQ(until(sdk::Validity::below_range).status, sdk::Validity::below_range);
  dev.send_continuously(frame(262077));
  EXPECT_EQ(until(sdk::Validity::above_range).status, sdk::Validity::above_range);
  dev.stop_sending();
  EXPECT_EQ(until(sdk::Validity::stale).status, sdk::Validity::stale);
  sensor.deactivate();
}
