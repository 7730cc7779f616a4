// Its constructor fails without saying where: a device that cannot be opened, as a plain
// std::runtime_error. The loader puts the message at the entry's `plugin:` key, with the instance.
#include "test_sensor.hpp"

#include <stdexcept>

namespace mint_test {
class ThrowsPlainly : public FixedSensor {
 public:
  explicit ThrowsPlainly(const CreateContext& ctx) : FixedSensor(ctx) {
    throw std::runtime_error("cannot open /dev/ttyMINT9: no such device");
  }
};
}  // namespace mint_test

MINT_PLUGIN(mint_test::ThrowsPlainly, "throws_plainly", "0.0.1", "constructor throws a plain exception (loader tests)")
