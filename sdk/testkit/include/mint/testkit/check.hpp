#pragma once
// The result type of every contract check, without GoogleTest: `mint plugin-check` runs the
// same checks as the GoogleTest wrappers (*_contract.hpp) and prints them.
//
// A check is one named property ("out-of-range targets read below_range / above_range"). It
// passes, fails (with a message saying what was seen), or is not checked (with the reason, e.g.
// no allocation counter in this program).
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mint::testkit {

enum class CheckStatus : std::uint8_t { passed, failed, not_checked };

constexpr const char* to_string(CheckStatus s) noexcept {
  switch (s) {
    case CheckStatus::passed: return "passed";
    case CheckStatus::failed: return "FAILED";
    case CheckStatus::not_checked: return "not checked";
  }
  return "unknown";
}

struct CheckResult {
  std::string name;
  CheckStatus status = CheckStatus::passed;
  std::string message;  // why it failed or was not checked; a note (figures) when it passed
  bool passed() const noexcept { return status == CheckStatus::passed; }
  bool failed() const noexcept { return status == CheckStatus::failed; }
};

using CheckReport = std::vector<CheckResult>;

inline bool all_passed(const CheckReport& r) {
  for (const auto& c : r)
    if (c.failed()) return false;
  return true;
}

inline std::size_t count(const CheckReport& r, CheckStatus s) {
  std::size_t n = 0;
  for (const auto& c : r) n += c.status == s;
  return n;
}

// Builds one check: every expect() that fails marks it failed and adds its message.
class Check {
 public:
  Check(CheckReport& report, std::string name) : report_(report) {
    report_.push_back(CheckResult{std::move(name), CheckStatus::passed, {}});
    index_ = report_.size() - 1;
  }
  // Returns `ok` so callers can stop early: `if (!c.expect(...)) return;`
  bool expect(bool ok, const std::string& message_if_not) {
    if (!ok) {
      CheckResult& r = report_[index_];
      r.status = CheckStatus::failed;
      if (!r.message.empty()) r.message += "; ";
      r.message += message_if_not;
    }
    return ok;
  }
  void note(const std::string& text) {
    CheckResult& r = report_[index_];
    if (r.status != CheckStatus::passed) return;
    if (!r.message.empty()) r.message += "; ";
    r.message += text;
  }
  void not_checked(const std::string& why) {
    report_[index_].status = CheckStatus::not_checked;
    report_[index_].message = why;
  }
  bool ok() const { return report_[index_].passed(); }

 private:
  CheckReport& report_;
  std::size_t index_;
};

// Streams anything into a string: str("got ", x, " mm").
template <class... T>
std::string str(const T&... parts) {
  std::ostringstream os;
  os.precision(9);
  (os << ... << parts);
  return os.str();
}

// Counts heap allocations between start() and stop() on the calling thread (sensor, robot and
// module kits). Empty: the no-allocation check is reported as not checked.
struct AllocationProbe {
  void (*start)() = nullptr;
  std::uint64_t (*stop)() = nullptr;  // stops counting, returns the count
  bool enabled() const noexcept { return start && stop; }
};

// Counts the heap allocations the calling thread makes while `fn(context)` runs (estimator,
// filter and compensator kits). Null: the no-allocation check is reported as not checked.
using CountAllocations = std::uint64_t (*)(void (*fn)(void*), void* context);

inline constexpr const char* kNoAllocationCounter =
    "no allocation counter in this program (tests: link mint::alloc_counter)";

}  // namespace mint::testkit
