#include "fault_detector.hpp"

#include <cmath>

namespace mint::perpendicularity {

const char* to_string(FaultCode c) noexcept {
  switch (c) {
    case FaultCode::none: return "none";
    case FaultCode::dropout: return "dropout";
    case FaultCode::not_finite: return "not_finite";
    case FaultCode::out_of_range: return "out_of_range";
    case FaultCode::stuck: return "stuck";
    case FaultCode::jump: return "jump";
    case FaultCode::stale: return "stale";
    case FaultCode::device: return "device";
    case FaultCode::filter: return "filter";
    case FaultCode::estimator: return "estimator";
    case FaultCode::compensator: return "compensator";
  }
  return "unknown";
}

// One literal per code: an event carries no text of its own (no allocation in the cycle).
#define MINT_FAULT_MESSAGES(NAME, CODE)                                                            \
  static_assert(static_cast<int>(FaultCode::NAME) == (CODE));                                      \
  case FaultCode::NAME:                                                                            \
    return onset ? "fault " #NAME " (" #CODE "): zero correction until it clears (docs/safety.md)" \
                 : "fault " #NAME " (" #CODE ") cleared after {} clean cycles";

namespace {

const char* fault_message(FaultCode c, bool onset) noexcept {
  switch (c) {
    MINT_FAULT_MESSAGES(dropout, 1)
    MINT_FAULT_MESSAGES(not_finite, 2)
    MINT_FAULT_MESSAGES(out_of_range, 3)
    MINT_FAULT_MESSAGES(stuck, 4)
    MINT_FAULT_MESSAGES(jump, 5)
    MINT_FAULT_MESSAGES(stale, 6)
    MINT_FAULT_MESSAGES(device, 7)
    MINT_FAULT_MESSAGES(filter, 8)
    MINT_FAULT_MESSAGES(estimator, 9)
    MINT_FAULT_MESSAGES(compensator, 10)
    case FaultCode::none: break;
  }
  return onset ? "fault: zero correction until it clears" : "fault cleared after {} clean cycles";
}

}  // namespace

#undef MINT_FAULT_MESSAGES

const char* fault_onset_message(FaultCode c) noexcept { return fault_message(c, true); }
const char* fault_cleared_message(FaultCode c) noexcept { return fault_message(c, false); }

void SensorFaultDetector::reset() noexcept {
  last_mm_ = sdk::kNaN;
  last_stamp_ns_ = 0;
  same_count_ = 0;
}

FaultCode SensorFaultDetector::check(const sdk::DistanceSample& s, sdk::Result sample_result,
                                     sdk::TimeNs now_ns) noexcept {
  // What the sensor itself says comes first.
  switch (s.status) {
    case sdk::Validity::valid: break;
    case sdk::Validity::no_signal: return FaultCode::dropout;
    case sdk::Validity::below_range:
    case sdk::Validity::above_range: return FaultCode::out_of_range;
    case sdk::Validity::stale: return FaultCode::stale;
    case sdk::Validity::fault: return FaultCode::device;
  }
  if (sdk::failed(sample_result)) return FaultCode::device;
  const double d = s.distance_mm;
  if (!std::isfinite(d)) return FaultCode::not_finite;
  if (d < s_.range_near_mm || d > s_.range_far_mm) return FaultCode::out_of_range;
  if (s_.max_age_ns > 0 && now_ns - s.stamp_ns > s_.max_age_ns) return FaultCode::stale;

  // Stuck and jump compare with the previous finite reading.
  FaultCode f = FaultCode::none;
  if (std::isfinite(last_mm_)) {
    same_count_ = d == last_mm_ ? same_count_ + 1 : 1;
    const double dt_s = static_cast<double>(s.stamp_ns - last_stamp_ns_) * 1e-9;
    if (s_.max_rate_mm_s > 0 && dt_s > 0 && std::abs(d - last_mm_) > s_.max_rate_mm_s * dt_s) f = FaultCode::jump;
  } else {
    same_count_ = 1;
  }
  if (s_.stuck_cycles > 0 && same_count_ >= s_.stuck_cycles) f = FaultCode::stuck;
  last_mm_ = d;
  last_stamp_ns_ = s.stamp_ns;
  return f;
}

FaultCode FaultLatch::update(FaultCode now) noexcept {
  if (now != FaultCode::none) {
    active_ = now;
    clean_ = 0;
  } else if (active_ != FaultCode::none && ++clean_ >= recover_cycles_) {
    active_ = FaultCode::none;
    clean_ = 0;
  }
  return active_;
}

}  // namespace mint::perpendicularity
