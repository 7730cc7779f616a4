// Leuze ODSL 8 (ODSL 8W4): laser triangulation distance sensor with a 4-20 mA output.
// The prototype's S1 and S3 (paper, Table 1). Figures and their sources: README.md.
#include <mint/sensor_model/datasheet_sensor.hpp>

namespace {

using mint::sensor_model::DeviceDescription;
using mint::sensor_model::Figures;
using mint::sensor_model::OutputKind;

DeviceDescription leuze_odsl8() {
  DeviceDescription d;
  d.model = "Leuze ODSL 8";
  //                near  far    resolution noise  linearity response
  d.datasheet = Figures{20.0, 500.0, 0.1, 0.25, 1.5, 15.0};
  // After the paper's calibration: systematic error removed, 0.254 mm repeatability (S1, S3).
  d.paper = Figures{20.0, 500.0, 0.1, 0.254, 0.0, 15.0};
  d.default_output = OutputKind::current;
  d.supports_voltage = true;
  d.supports_current = true;
  d.rail_tolerance_v = 0.01;
  d.default_adc_bits = 16;
  return d;
}

const DeviceDescription kDevice = leuze_odsl8();

class LeuzeOdsl8 final : public mint::sensor_model::DatasheetSensor {
 public:
  static constexpr const auto& kParams = mint::sensor_model::kDatasheetSensorParams;
  explicit LeuzeOdsl8(const mint::sdk::CreateContext& ctx) : DatasheetSensor(ctx, kDevice) {}
};

}  // namespace

MINT_PLUGIN(LeuzeOdsl8, "leuze_odsl8", "0.1.0", "Leuze ODSL 8 laser distance sensor (datasheet model, 4-20 mA)")
