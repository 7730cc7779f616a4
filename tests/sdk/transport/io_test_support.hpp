#pragma once
// Shared by the transport tests: a CreateContext for make_source, bounded waiting, a report sink.
#include <support/plugin_fixture.hpp>

#include <mint/sdk/sources.hpp>

#include <chrono>
#include <map>
#include <string>
#include <thread>

namespace mint::testing {

struct SourceContext {
  PluginHost host;
  sdk::Params params;
  sdk::CreateContext ctx{"perp.S1",  params, *host.logger, host.events, host.services, host.channels, host,
                         host.cycle, 1};
};

// Polls `done` every millisecond for at most `limit`; true when it came true. The limit only
// bounds a failing test: passing tests never wait for it.
template <class Pred>
bool eventually(Pred done, std::chrono::milliseconds limit = std::chrono::milliseconds(5000)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

struct MapSink : sdk::ReportSink {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  void number(std::string_view k, double v) override { numbers[std::string(k)] = v; }
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
};

inline MapSink report_of(const sdk::DistanceSource& s) {
  MapSink m;
  s.report(m);
  return m;
}

}  // namespace mint::testing
