// Built with -D_GLIBCXX_USE_CXX11_ABI=0 (tests/core/broken_plugins/CMakeLists.txt): it calls an SDK
// function taking a std::string, which the SDK (built with the default ABI, 1) defines only for
// the other std::string. Loading it must fail, explained (loader_test).
#include "test_sensor.hpp"

#include <string>

namespace mint_test {
class OldStringAbiSensor : public FixedSensor {
 public:
  explicit OldStringAbiSensor(const CreateContext& ctx) : FixedSensor(ctx) {
    (void)Params::parse("{}", std::string("old_string_abi"));
  }
};
}  // namespace mint_test

MINT_PLUGIN(mint_test::OldStringAbiSensor, "old_string_abi", "0.0.1", "std::string of the other C++ ABI (loader tests)")
