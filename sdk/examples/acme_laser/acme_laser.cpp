// acme_laser: the datasheet model of a (fictitious) ACME AL-300 triangulation laser, 30..300 mm,
// 4-20 mA. An example of an out-of-tree sensor plugin built on the installed SDK alone: the device
// is its datasheet table; the model (response, linearity, noise, resolution, output stage and its
// NE 43 levels), every source kind, `faults:` and `calibration:` come with the SDK's
// sensor_model::DatasheetSensor (docs/sensors.md).
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace acme {

constexpr mint::sensor_model::DeviceDescription kAcmeLaser{
    .model = "ACME AL-300",
    // Repeatability "20 um (2 sigma)" on the datasheet: the model takes one sigma.
    //            near  far    resolution repeatability, 1 sigma                                  linearity response
    .datasheet = {30.0, 300.0, 0.005, mint::sensor_model::one_sigma(0.02, mint::sensor_model::Repeatability::two_sigma),
                  0.06, 1.0},
    .default_output = mint::sensor_model::OutputKind::current,  // 4-20 mA over the range
    .supports_voltage = false,
    .supports_current = true,
};

}  // namespace acme

MINT_DATASHEET_SENSOR(AcmeLaser, acme::kAcmeLaser, "acme_laser", "0.1.0",
                      "ACME AL-300 triangulation laser 30..300 mm, 4-20 mA (example out-of-tree sensor)")
