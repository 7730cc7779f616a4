#pragma once
// The GoogleTest side of the contract kits: a failed check becomes a test failure that names
// the check; a check not done is printed. Also the allocation probe over the in-tree
// counter when the program links it.
#include <mint/testkit/check.hpp>

#include <gtest/gtest.h>

#include <iostream>

#if __has_include(<mint/alloc_counter.hpp>)
#include <mint/alloc_counter.hpp>
#define MINT_TESTKIT_HAS_ALLOC_COUNTER 1
#endif

namespace mint::testkit {

inline void expect_checks_passed(const CheckReport& report) {
  for (const auto& c : report) {
    if (c.failed()) ADD_FAILURE() << "contract check '" << c.name << "' failed: " << c.message;
    else if (c.status == CheckStatus::not_checked)
      std::cout << "[ not checked ] " << c.name << ": " << c.message << "\n";
  }
}

#ifdef MINT_TESTKIT_HAS_ALLOC_COUNTER
// The probe over the SDK's counter (sdk/testkit/alloc_counter); the test program must link `mint::alloc_counter`.
inline AllocationProbe alloc_counter_probe() {
  return {[] { mint::testing::AllocCounter::start(); },
          [] {
            mint::testing::AllocCounter::stop();
            return mint::testing::AllocCounter::count();
          }};
}
#endif

}  // namespace mint::testkit
