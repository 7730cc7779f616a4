#pragma once
// A minimal sensor for the loader tests: reports the distance it was configured with.
#include <mint/sdk/sensor.hpp>

#include <atomic>

namespace mint_test {

using namespace mint::sdk;

class FixedSensor : public DistanceSensor {
 public:
  static constexpr ParamSpec kParams[] = {
      {"distance_mm", ParamType::number, true, "mm", nullptr, "the distance it reports", 0.0, 1000.0},
  };
  explicit FixedSensor(const CreateContext& ctx) : distance_mm_(ctx.params.number("distance_mm")) {}
  SensorSpec spec() const noexcept override {
    SensorSpec s;
    s.range_far_mm = 1000.0;
    s.resolution_mm = 0.001;
    return s;
  }

 protected:
  Result on_mount(const SensorMount&) override { return Result::ok; }
  Result on_sample(TimeNs now_ns, DistanceSample& out) override {
    out = DistanceSample{distance_mm_, 0.0, now_ns, Validity::valid};
    return Result::ok;
  }

 private:
  double distance_mm_;
};

inline Plugin* create_fixed(const CreateContext& ctx, char* error, std::size_t size) {
  try {
    return new FixedSensor(ctx);
  } catch (const std::exception& e) {
    detail::write_error(error, size, e.what());
  }
  return nullptr;
}
inline void destroy_plugin(Plugin* p) { delete p; }

}  // namespace mint_test

// An info record with chosen (wrong) fields and a working FixedSensor factory.
#define MINT_TEST_INFO(STRUCT_SIZE, ABI, KIND, NAME, BUILD_ID)                                          \
  extern "C" __attribute__((visibility("default"))) const ::mint::sdk::PluginInfo* mint_plugin_info() { \
    static const ::mint::sdk::PluginInfo info{STRUCT_SIZE,                                              \
                                              ABI,                                                      \
                                              KIND,                                                     \
                                              NAME,                                                     \
                                              "0.0.1",                                                  \
                                              "broken on purpose (loader tests)",                       \
                                              MINT_SDK_VERSION_STRING,                                  \
                                              BUILD_ID,                                                 \
                                              mint_test::FixedSensor::kParams,                          \
                                              std::size(mint_test::FixedSensor::kParams),               \
                                              &mint_test::create_fixed,                                 \
                                              &mint_test::destroy_plugin};                              \
    return &info;                                                                                       \
  }
