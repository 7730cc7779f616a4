#include <mint/sensor_model/fault_injection.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace mint::sensor_model {

namespace {

struct KindName {
  const char* name;
  InjectedFault kind;
};
constexpr KindName kKinds[] = {
    {"dropout", InjectedFault::dropout}, {"nan", InjectedFault::nan},
    {"inf", InjectedFault::inf},         {"out_of_range", InjectedFault::out_of_range},
    {"stuck", InjectedFault::stuck},     {"jump", InjectedFault::jump},
    {"stale", InjectedFault::stale},     {"error", InjectedFault::error},
    {"throw", InjectedFault::raise},     {"overrun", InjectedFault::overrun},
    {"stall", InjectedFault::stall},
};

sdk::TimeNs seconds_to_ns(double s) { return static_cast<sdk::TimeNs>(std::llround(s * 1e9)); }

}  // namespace

FaultInjector::FaultInjector(const sdk::Params& faults, double range_far_mm) {
  if (!faults.is_list()) faults.fail("", "expected a list of {kind, at_s, for_s, value_mm | busy_ms}");
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const sdk::Params e = faults.at(i);
    if (!e.is_map()) e.fail("", "expected a map {kind, at_s, for_s, value_mm | busy_ms}");
    e.reject_unknown_keys({"kind", "at_s", "for_s", "value_mm", "busy_ms"});
    const std::string kind = e.string("kind");
    FaultWindow w;
    bool known = false;
    std::string names;
    for (const auto& k : kKinds) {
      names += (names.empty() ? "" : ", ") + std::string(k.name);
      if (kind == k.name) {
        w.kind = k.kind;
        known = true;
      }
    }
    if (!known) e.fail("kind", "unknown fault kind '" + kind + "' (known: " + names + ")");
    w.start_ns = seconds_to_ns(e.number_in("at_s", 0.0, 1e7));
    w.end_ns = e.has("for_s") ? w.start_ns + seconds_to_ns(e.number_in("for_s", 0.0, 1e7))
                              : std::numeric_limits<sdk::TimeNs>::max();
    const bool takes_mm = w.kind == InjectedFault::out_of_range || w.kind == InjectedFault::jump;
    const bool takes_ms = w.kind == InjectedFault::overrun || w.kind == InjectedFault::stall;
    if (e.has("value_mm") && !takes_mm) e.fail("value_mm", "only out_of_range and jump take value_mm");
    if (e.has("busy_ms") && !takes_ms) e.fail("busy_ms", "only overrun and stall take busy_ms");
    if (w.kind == InjectedFault::out_of_range) w.value = e.number_or("value_mm", range_far_mm + 100.0);
    if (w.kind == InjectedFault::jump) w.value = e.number_or("value_mm", 10.0);
    if (takes_ms) w.value = e.has("busy_ms") ? e.number_in("busy_ms", 0.0, 60'000.0) : 5.0;
    windows_.push_back(w);
  }
}

sdk::Result FaultInjector::apply(sdk::TimeNs now_ns, sdk::DistanceSample& out, sdk::Result clean) {
  const sdk::DistanceSample clean_out = out;
  sdk::Result r = clean;
  bool holding = false;
  auto valid_reading = [&](double mm) {
    out.distance_mm = mm;
    out.status = sdk::Validity::valid;
    r = sdk::Result::ok;
  };
  for (const FaultWindow& w : windows_) {
    if (now_ns < w.start_ns || now_ns >= w.end_ns) continue;
    switch (w.kind) {
      case InjectedFault::dropout:
        out = sdk::DistanceSample{sdk::kNaN, sdk::kNaN, now_ns, sdk::Validity::no_signal};
        r = sdk::Result::no_data;
        break;
      case InjectedFault::nan: valid_reading(sdk::kNaN); break;
      case InjectedFault::inf: valid_reading(std::numeric_limits<double>::infinity()); break;
      case InjectedFault::out_of_range: valid_reading(w.value); break;
      case InjectedFault::jump: out.distance_mm += w.value; break;
      case InjectedFault::stuck:
      case InjectedFault::stale:
        // The reading of the tick before the fault began, again and again.
        holding = true;
        out = held_;
        if (w.kind == InjectedFault::stuck) out.stamp_ns = now_ns;
        r = held_.status == sdk::Validity::valid ? sdk::Result::ok : r;
        break;
      case InjectedFault::error: r = sdk::Result::fault; break;
      case InjectedFault::raise: throw std::runtime_error("injected fault: sensor sample() throws");
      case InjectedFault::overrun: {
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(std::llround(w.value * 1e3));
        while (std::chrono::steady_clock::now() < until) {
        }
        break;
      }
      case InjectedFault::stall:
        std::this_thread::sleep_for(std::chrono::microseconds(std::llround(w.value * 1e3)));
        break;
    }
  }
  if (!holding) held_ = clean_out;
  return r;
}

}  // namespace mint::sensor_model
