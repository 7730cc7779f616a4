#pragma once
// `mint check`'s dry run: a configuration that loads can still do nothing (a surface outside the
// sensors' range faults every tick). An offline configuration is run for a few cycles into a
// scratch folder and each module that was in fault on most of them is named, with what its
// report says about it.
#include <mint/core/runtime.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace mint::app {

// The warnings of a dry run of `cycles` ticks (none when the clock is not offline: a real
// controller or wall clock is not run by a check). The runtime is run once: use it for nothing
// after.
std::vector<std::string> dry_run_warnings(core::Runtime& runtime, std::uint64_t cycles);

}  // namespace mint::app
