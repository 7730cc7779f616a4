// Leuze ODSL 8 (ODSL 8W4): laser triangulation distance sensor with a 4-20 mA output.
// The prototype's S1 and S3 (paper, Table 1). Figures and their sources: README.md.
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace {

using mint::sensor_model::OutputKind;

constexpr mint::sensor_model::DeviceDescription kLeuzeOdsl8{
    .model = "Leuze ODSL 8",
    //            near  far    resolution noise  linearity response
    .datasheet = {20.0, 500.0, 0.1, 0.25, 1.5, 15.0},
    // After the paper's calibration: systematic error removed, 0.254 mm repeatability (S1, S3).
    .paper = {20.0, 500.0, 0.1, 0.254, 0.0, 15.0},
    .default_output = OutputKind::current,  // the W4 variant; 0-10 V variants exist too
    .supports_current = true,
};

}  // namespace

MINT_DATASHEET_SENSOR(LeuzeOdsl8, kLeuzeOdsl8, "leuze_odsl8", "0.1.0",
                      "Leuze ODSL 8 laser distance sensor (datasheet model, 4-20 mA)")
