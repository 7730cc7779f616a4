#pragma once
// The core's last word on every correction: whatever the modules ask, the increment sent to the
// robot stays within the configured per-cycle step, step-change (rate) and total (since
// activation) limits.
#include <mint/core/config.hpp>
#include <mint/sdk/types.hpp>

namespace mint::core {

enum class LimitOutcome { within, step_scaled, rate_limited, total_refused, invalid_refused };

class CorrectionLimiter {
 public:
  explicit CorrectionLimiter(const LimitsConfig& limits) : limits_(limits) {}

  // Scales an over-large increment down and refuses (sets to identity) one that is not finite or
  // not rigid, by the one clipping rule (mint/sdk/step_limit.hpp, docs/architecture.md: rotation
  // and translation by the same factor, which keeps a pivot about a point to first order), and
  // refuses an increment that would take the accumulated correction outside the total limits. Increments that move back
  // toward the start are always allowed. Then the rate limit: the change from the previous sent increment (rotation
  // vector and translation, each against its own limit) is scaled down so the increment moves toward the request by at
  // most the allowed change. A hold (exactly the identity, asked by the modules or forced by a fault) is never rate
  // limited: stopping the correction is always allowed.
  LimitOutcome apply(sdk::Pose& increment) const noexcept;

  // Records an increment as sent (accumulates the total correction; the next rate limit is
  // measured from it).
  void commit(const sdk::Pose& increment) noexcept {
    total_ = total_ * increment;
    previous_ = increment;
  }
  // The robot did not take the last increment: the next one is measured from rest.
  void not_sent() noexcept { previous_.setIdentity(); }

  const sdk::Pose& total() const noexcept { return total_; }

 private:
  LimitsConfig limits_;
  sdk::Pose total_ = sdk::Pose::Identity();
  sdk::Pose previous_ = sdk::Pose::Identity();
};

}  // namespace mint::core
