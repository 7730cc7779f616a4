// A sensor found only on an extra plugin directory (never installed, not on the default search
// path): the package commands' tests run it through --plugin-path. A datasheet model with figures
// of its own (30..330 mm, 0.05 mm), so a command that used another sensor would print others.
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace {
constexpr mint::sensor_model::DeviceDescription kExtraLaser{
    .model = "extra laser (tests)",
    .datasheet = {30.0, 330.0, 0.01, 0.05, 0.0, 5.0},
};
}  // namespace

MINT_DATASHEET_SENSOR(ExtraLaser, kExtraLaser, "extra_laser", "0.0.1", "test-only sensor for --plugin-path (tests)")
