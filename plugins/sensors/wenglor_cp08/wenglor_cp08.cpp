// Wenglor CP08MHT80: high-precision laser distance sensor, the DFP's three sensors (paper,
// Table 1: 10 um). Read digitally by default. Figures and their sources: README.md.
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace {

// The paper measured no repeatability for this sensor: no paper figures, the preset `paper` is
// the datasheet.
constexpr mint::sensor_model::DeviceDescription kWenglorCp08{
    .model = "Wenglor CP08MHT80",
    //            near  far    resolution noise  linearity response
    .datasheet = {50.0, 110.0, 0.002, 0.005, 0.010, 1.0},
    .default_output = mint::sensor_model::OutputKind::digital,
    .supports_current = true,
    .supports_digital = true,
    .digital_count_mm = 0.001,  // one count = 1 um; code 0x7FFFFFFF = above range / no target
};

}  // namespace

MINT_DATASHEET_SENSOR(WenglorCp08, kWenglorCp08, "wenglor_cp08", "0.1.0",
                      "Wenglor CP08MHT80 laser distance sensor (datasheet model, digital 1 um)")
