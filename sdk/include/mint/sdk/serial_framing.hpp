#pragma once
// A serial device's own framing for `source: { kind: serial, ... }`: bytes in, readings out. A
// sensor plugin whose device speaks a protocol the SDK does not know (a binary one, say) gives
// the serial source its framing; the source keeps everything else: the I/O thread, reconnects,
// the staleness check (max_age_ms) and the end-of-run counters. docs/sensors.md "A plugin's own
// serial framing" shows a 3-byte framing (two marker bits and six data bits a byte).
#include <mint/sdk/sources.hpp>

#include <cstdint>
#include <memory>
#include <span>

namespace mint::sdk {

// What one byte completed.
enum class FrameResult : std::uint8_t {
  incomplete,     // nothing yet
  value,          // a reading, in the framing's unit()
  no_object,      // the device says it measured nothing (a fresh reading without a distance)
  framing_error,  // bytes that do not fit the framing: counted, dropped; the framing resynchronises
};

class SerialFraming {
 public:
  virtual ~SerialFraming() = default;
  // "mm": a reading is the device's distance (the source delivers SourceKind::measured_distance);
  // "counts": its digital output code (SourceKind::signal in counts, which the sensor's output
  // stage decodes: the device's zero code and its out-of-range codes).
  virtual const char* unit() const noexcept = 0;
  // One byte from the line, on the source's I/O thread: never allocates, blocks or throws.
  virtual FrameResult feed(std::uint8_t byte, double& value) noexcept = 0;
  // Forget a partial frame (called when the line is opened again).
  virtual void reset() noexcept = 0;
};

// A plugin's framing, picked by the source's `protocol:` value (before the SDK's own protocols).
struct SerialFramingEntry {
  const char* protocol = "";                           // e.g. "optoncdt_binary"
  std::unique_ptr<SerialFraming> (*make)() = nullptr;  // a fresh framing for one source
};

// make_source() with the plugin's framings offered to `kind: serial`. The other kinds ignore them.
std::unique_ptr<DistanceSource> make_source(const Params& source, const CreateContext& ctx,
                                            std::span<const SerialFramingEntry> framings);

}  // namespace mint::sdk
