// Banner L-GAGE Q50 (Q50AVU): LED triangulation sensor with a 0-10 V output over its window.
// The prototype's S2 (paper, Table 1). Figures and their sources: README.md.
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace {

constexpr mint::sensor_model::DeviceDescription kBannerQ50{
    .model = "Banner L-GAGE Q50AVU",
    //            near   far    resolution noise  linearity response
    .datasheet = {50.0, 400.0, 0.1, 0.5, 3.5, 10.0},
    // After the paper's calibration: systematic error removed, 0.938 mm repeatability (S2).
    .paper = {50.0, 400.0, 0.1, 0.938, 0.0, 10.0},
    // The "U" model drives 0-10 V (the default); the "I" models 4-20 mA.
    .supports_current = true,
};

}  // namespace

MINT_DATASHEET_SENSOR(BannerQ50, kBannerQ50, "banner_q50", "0.1.0",
                      "Banner L-GAGE Q50 LED triangulation distance sensor (datasheet model, 0-10 V)")
