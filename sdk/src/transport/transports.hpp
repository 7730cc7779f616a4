#pragma once
// The transport sources of make_source() (sources.cpp): each reads its keys from the `source:`
// node, throwing a located ConfigError on a bad one, and returns a source whose I/O thread
// starts with start().
#include <mint/sdk/serial_framing.hpp>
#include <mint/sdk/sources.hpp>

#include <memory>
#include <span>

namespace spdlog {
class logger;
}

namespace mint::sdk::transport {

std::unique_ptr<DistanceSource> make_modbus_tcp_source(const Params& source);
// `framings`: a plugin's own (serial_framing.hpp), chosen by `protocol:` before the SDK's.
// `log`: where the I/O thread says that the device cannot be opened (once a failing streak, the
// device named) and that it is open again; null: nowhere.
std::unique_ptr<DistanceSource> make_serial_source(const Params& source, std::span<const SerialFramingEntry> framings,
                                                   spdlog::logger* log = nullptr);

// A required duration in ms, in [min_ms, max_ms], as ns.
TimeNs required_ms(const Params& p, const char* key, double min_ms, double max_ms);

}  // namespace mint::sdk::transport
