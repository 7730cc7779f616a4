// The perpendicularity module of the paper: distance sensors → filter → plane estimator (plus
// shadow estimators, recorded side by side) → correction law (Eq. 7, 8) → compensator → a
// flange-frame increment that tilts the module square to the surface about the drilling point
// (the spot A of S1 unless `drill_point_mm` puts the tool axis elsewhere).
#include "correction_law.hpp"
#include "fault_detector.hpp"
#include "layout.hpp"
#include "principle_error.hpp"

#include <mint/sdk/compensator.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/filter.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/history.hpp>
#include <mint/sdk/module.hpp>
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/sim_world.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <cmath>

namespace mint::perpendicularity {

namespace {

using sdk::ChannelId;
using sdk::ParamSpec;
using sdk::ParamType;

enum class InflightPolicy { all, last, none };

struct SubPlugin {
  std::string plugin;
  std::string instance;
  sdk::Params params;
};

SubPlugin read_sub(const sdk::Params& e, const std::string& default_prefix) {
  e.reject_unknown_keys({"plugin", "name", "params"});
  SubPlugin s;
  s.plugin = e.string("plugin");
  s.instance = default_prefix + "." + e.string_or("name", s.plugin);
  s.params = e.child_or_empty("params");
  return s;
}

// Channels of one estimator's output; with_std: also the tilt's standard deviation from the
// sensors' noise (NaN when the estimator does not compute it).
struct EstimateChannels {
  sdk::OwnedChannel rx, ry, quality;
  sdk::OwnedChannel rx_std, ry_std;
  void add(sdk::Channels& ch, const std::string& prefix, bool with_std = false) {
    rx = ch.add(prefix + "theta_rx_deg");
    ry = ch.add(prefix + "theta_ry_deg");
    quality = ch.add(prefix + "quality");
    if (with_std) {
      rx_std = ch.add(prefix + "theta_rx_std_deg");
      ry_std = ch.add(prefix + "theta_ry_std_deg");
    }
  }
  void write(sdk::Channels& ch, const sdk::PlaneEstimate& e, bool ok) const {
    ch.set(rx, ok ? sdk::rad2deg(e.theta_rx_rad) : sdk::kNaN);
    ch.set(ry, ok ? sdk::rad2deg(e.theta_ry_rad) : sdk::kNaN);
    ch.set(quality, ok ? e.quality : sdk::kNaN);
    if (rx_std != sdk::kNoChannel) {
      ch.set(rx_std, ok ? sdk::rad2deg(e.theta_rx_std_rad) : sdk::kNaN);
      ch.set(ry_std, ok ? sdk::rad2deg(e.theta_ry_std_rad) : sdk::kNaN);
    }
  }
};

}  // namespace

class Perpendicularity final : public sdk::Module {
 public:
  static constexpr ParamSpec kParams[] = {
      {"mount", ParamType::map, true, "", nullptr, "F_H_S: the module frame in the flange frame {xyz_mm, abc_deg}"},
      {"sensors", ParamType::list, true, "", nullptr,
       "3..8 sensors {name, plugin, pose: {xyz_mm, abc_deg}, params}; S1 first"},
      {"filter", ParamType::map, false, "", nullptr, "distance filter {plugin, params}; none when absent"},
      {"estimator", ParamType::map, true, "", nullptr, "primary plane estimator {plugin, params}"},
      {"shadow_estimators", ParamType::list, false, "", nullptr, "estimators run on the same distances, recorded only"},
      {"compensator", ParamType::map, true, "", nullptr, "compensator G_C {plugin, params}"},
      {"inflight", ParamType::string, false, "", "all", "in-flight increments Eq. 8 compensates: all | last | none"},
      {"pivot", ParamType::string, false, "", "spot",
       "turn about: spot (the drilling point on the surface; S1's spot without drill_point_mm) | flange (flange "
       "origin)"},
      {"drill_point_mm", ParamType::number_list, false, "mm", nullptr,
       "[x, y] in the module frame: where the tool axis (z) crosses the sensors' plane, inside the sensors' "
       "layout; the estimators report the normal where that axis meets the surface. Default: S1's beam origin "
       "(S1's spot is the pivot)"},
      {"square_tolerance_deg", ParamType::number_list, true, "deg", nullptr,
       "[rx, ry]: |theta| within these for square_cycles cycles = square", 0.0, 45.0},
      {"square_cycles", ParamType::integer, false, "cycles", "10", "cycles within tolerance before `square`", 1, 1e6},
      {"measurement_delay_ms", ParamType::number, false, "ms", nullptr,
       "how old the distances are when they arrive (Eq. 7 pairs them with FIST of that time); "
       "default: the slowest sensor's declared response time",
       0, 1000},
      {"fault_detection", ParamType::map, false, "", nullptr,
       "sensor-fault detection {stuck_cycles (0 = off), max_rate_mm_s (0 = off), max_age_ms, recover_cycles}; "
       "see docs/safety.md"},
  };

  explicit Perpendicularity(const sdk::CreateContext& ctx)
      : name_(ctx.instance_name), channels_(ctx.channels), events_(ctx.events) {
    const sdk::Params& p = ctx.params;
    layout_ = read_layout(p);
    const std::string prefix(ctx.instance_name);
    create_sensors(ctx, prefix);
    if (p.has("filter")) {
      const auto f = read_sub(p.child("filter"), prefix + ".filter");
      filter_ = ctx.factory.create<sdk::Filter>(f.plugin, f.instance, f.params);
      const double period_s = static_cast<double>(ctx.cycle.period_ns) * 1e-9;
      if (const auto r = filter_->prepare(sensors_.size(), period_s); sdk::failed(r))
        p.child("filter").fail("", "filter refused " + std::to_string(sensors_.size()) + " channels");
    }
    create_estimators(ctx, prefix);
    {
      const auto c = read_sub(p.child("compensator"), prefix + ".compensator");
      compensator_ = ctx.factory.create<sdk::Compensator>(c.plugin, c.instance, c.params);
    }
    constexpr InflightPolicy kInflight[] = {InflightPolicy::all, InflightPolicy::last, InflightPolicy::none};
    inflight_ = kInflight[p.choice("inflight", {"all", "last", "none"})];
    pivot_about_spot_ = p.choice("pivot", {"spot", "flange"}) == 0;
    const auto tol = p.numbers<2>("square_tolerance_deg");
    square_tol_rad_ = {sdk::deg2rad(tol[0]), sdk::deg2rad(tol[1])};
    square_cycles_ = p.integer("square_cycles");
    read_measurement_delay(p, ctx.cycle.period_ns);
    read_fault_detection(p, ctx.cycle.period_ns);
    check_principle_error(ctx, tol);
    add_channels(ctx.channels, prefix);
    ctx.log.info(
        "{}: {} sensors, estimator + {} shadow(s), {} filter, pivot about {}{}, in-flight policy {}, "
        "measurement delay {} cycles",
        name_, sensors_.size(), shadows_.size(), filter_ ? "a" : "no", p.string("pivot"),
        layout_.drill_point_mm
            ? fmt::format(" (drilling point {}, {} mm)", layout_.drill_point_mm->x(), layout_.drill_point_mm->y())
            : std::string(),
        p.string("inflight"), measurement_delay_cycles_);
  }

  void report(sdk::ReportSink& sink) const override {
    sink.number("cycles", static_cast<double>(cycles_));
    sink.number("invalid_cycles", static_cast<double>(invalid_cycles_));
    sink.number("estimator_failures", static_cast<double>(estimator_failures_));
    sink.number("square_cycles_total", static_cast<double>(square_total_));
    if (!check_warning_.empty()) sink.text("check_warning", check_warning_);
    sink.number("fault_cycles", static_cast<double>(fault_cycles_));
    sink.number("faults", static_cast<double>(fault_onsets_));
    // The fault cycles by cause, by name (the `<module>.fault` column holds the code).
    for (std::size_t c = 1; c < fault_cycles_by_code_.size(); ++c)
      sink.number(std::string("fault_cycles_") + to_string(static_cast<FaultCode>(c)),
                  static_cast<double>(fault_cycles_by_code_[c]));
    // Each sensor's own figures (statuses, a transport's reads, timeouts, reconnects, stale
    // reads) under its name: "S1.samples_valid", "S1.source_timeouts".
    struct Prefixed final : sdk::ReportSink {
      sdk::ReportSink& to;
      std::string prefix;
      Prefixed(sdk::ReportSink& t, std::string p) : to(t), prefix(std::move(p)) {}
      void number(std::string_view k, double v) override { to.number(prefix + std::string(k), v); }
      void text(std::string_view k, std::string_view v) override { to.text(prefix + std::string(k), v); }
    };
    for (std::size_t i = 0; i < sensors_.size(); ++i) {
      Prefixed sub(sink, layout_.sensors[i].name + ".");
      sensors_[i]->report(sub);
      sub.number("sample_threw", static_cast<double>(sample_threw_[i]));  // the sensor plugin's fault
    }
  }

 protected:
  sdk::Result on_activate() override {
    for (auto& s : sensors_)
      if (const auto r = s->activate(); sdk::failed(r)) return r;
    if (filter_) filter_->reset();
    compensator_->reset();
    history_.clear();
    fist_history_.clear();
    for (auto& d : detectors_) d.reset();
    latch_.reset();
    square_run_ = 0;
    return sdk::Result::ok;
  }
  sdk::Result on_deactivate() override {
    for (auto& s : sensors_) s->deactivate();
    return sdk::Result::ok;
  }
  // Tilt only, about the pivot (the spot A) in the module's axes: no twist about the tool axis,
  // no translation of the spot. The feed along z is left to a drilling module.
  sdk::DofSet on_claims() const override { return {sdk::Dof::rx, sdk::Dof::ry}; }

  sdk::Result on_update(const sdk::CycleContext& ctx, sdk::ModuleOutput& out) override {
    ++cycles_;
    // The history of what the core really sent and of FIST: newest at index 0.
    if (ctx.tick > 0) push_history(ctx.last_sent);
    if (ctx.robot && ctx.robot->valid) push_fist(ctx.robot->fist);
    Tick t;
    sample_sensors(ctx, t);
    filter_distances(t);
    estimate_planes(t);
    out.correction = sdk::Correction::zero();
    out.state = sdk::ModuleState::holding;
    // A fault (this cycle's, or one not yet followed by recover_cycles clean cycles) holds.
    const FaultCode was = latch_.active();
    latch_.update(t.fault);
    const bool robot_ok = ctx.robot && ctx.robot->valid;
    t.usable = t.est_ok && robot_ok && latch_.active() == FaultCode::none;
    if (t.usable) correct(ctx, t, out);
    else hold(ctx, t);
    supervise_faults(ctx, t, was, out);
    publish(t, out);
    return sdk::Result::ok;
  }

 private:
  // What one cycle found, passed from step to step of on_update (no allocation). The steps are
  // not noexcept: a plugin that throws inside one is contained by the module's NVI wrapper.
  struct Tick {
    FaultCode fault = FaultCode::none;
    std::size_t fault_sensor = 0;  // 1-based, 0 = none
    bool raw_valid = true;         // every raw reading valid
    bool valid = true;             // every filtered reading valid and finite
    sdk::PlaneEstimate est;
    bool est_ok = false;
    bool usable = false;  // a correction can be computed this cycle
    sdk::Vec3 increment = sdk::Vec3::Zero();
    sdk::Vec3 err = sdk::Vec3::Constant(sdk::kNaN);
  };

  // Sample, and classify every reading before anything uses it: a faulty one is marked so,
  // whatever its status said, and the filter and estimators never see it as valid.
  void sample_sensors(const sdk::CycleContext& ctx, Tick& t) {
    for (std::size_t i = 0; i < sensors_.size(); ++i) {
      const sdk::Result sr = sensors_[i]->sample(ctx.now_ns, raw_[i]);
      if (sr == sdk::Result::plugin_threw) ++sample_threw_[i];  // the sensor's fault, counted as its own
      const FaultCode f = detectors_[i].check(raw_[i], sr, ctx.now_ns);
      if (f != FaultCode::none) {
        raw_[i].status = sdk::Validity::fault;
        if (t.fault == FaultCode::none) {
          t.fault = f;
          t.fault_sensor = i + 1;
        }
      }
      t.raw_valid = t.raw_valid && raw_[i].valid();
    }
  }

  void filter_distances(Tick& t) {
    const std::size_t n = sensors_.size();
    const std::span<const sdk::DistanceSample> raw(raw_.data(), n);
    const std::span<sdk::DistanceSample> filtered(filtered_.data(), n);
    if (filter_) {
      if (sdk::failed(filter_->update(raw, filtered))) {
        for (auto& f : filtered) f.status = sdk::Validity::fault;
        if (t.fault == FaultCode::none) t.fault = FaultCode::filter;
      }
    } else {
      std::copy(raw.begin(), raw.end(), filtered.begin());
    }
    for (std::size_t i = 0; i < n; ++i) {
      t.valid = t.valid && filtered[i].valid() && std::isfinite(filtered[i].distance_mm);
      distances_[i] = filtered[i].distance_mm;
      raw_distances_[i] = raw_[i].distance_mm;
      channels_.set(ch_filtered_[i], filtered[i].distance_mm);
    }
  }

  // Raw-distance estimate (Fig. 9's black line), primary, shadows.
  void estimate_planes(Tick& t) {
    const std::size_t n = sensors_.size();
    const std::span<const double> dist(distances_.data(), n);
    sdk::PlaneEstimate raw_est;
    const bool raw_ok = t.raw_valid && estimate(*estimator_, {raw_distances_.data(), n}, raw_est);
    raw_ch_.write(channels_, raw_est, raw_ok);
    t.est_ok = t.valid && estimate(*estimator_, dist, t.est);
    if (t.valid && !t.est_ok) {
      ++estimator_failures_;
      if (t.fault == FaultCode::none) t.fault = FaultCode::estimator;
    }
    // Every raw reading was clean but the filter gave something unusable: the filter's fault.
    if (!t.valid && t.fault == FaultCode::none) t.fault = FaultCode::filter;
    est_ch_.write(channels_, t.est, t.est_ok);
    for (std::size_t k = 0; k < shadows_.size(); ++k) {
      sdk::PlaneEstimate se;
      const bool ok = t.valid && estimate(*shadows_[k], dist, se);
      shadow_ch_[k].write(channels_, se, ok);
    }
  }

  // The correction law (docs/conventions.md): the error from the predicted pose, the
  // compensator's step, the increment about the pivot.
  void correct(const sdk::CycleContext& ctx, Tick& t, sdk::ModuleOutput& out) {
    const sdk::RobotState& rs = *ctx.robot;
    const sdk::Pose predicted = predicted_flange(rs.fsoll, in_flight(ctx.limits.transport_delay_cycles));
    const TiltError te =
        tilt_error(fist_at_measurement(), predicted, layout_.flange_T_module, t.est.origin_mm, t.est.normal);
    sdk::CompensatorInput in;
    in.error_rad = te.from_predicted_rad;
    in.measured_error_rad = te.from_measured_rad;
    in.period_s = ctx.period_s;
    in.max_step_rad = ctx.limits.max_step_rotation_rad;
    in.delay_cycles = ctx.limits.transport_delay_cycles;
    in.measurement_valid = true;
    t.err = te.from_measured_rad;
    if (sdk::succeeded(compensator_->compensate(in, t.increment)) && t.increment.allFinite()) {
      const sdk::Vec3 pivot = pivot_about_spot_ ? te.spot_base_mm : predicted.translation();
      out.correction.delta = pivot_increment(predicted, layout_.flange_T_module, t.increment, pivot);
      out.pivot = pivot_frame(predicted, layout_.flange_T_module, pivot);
      out.state = t.increment.isZero(0.0) ? sdk::ModuleState::holding : sdk::ModuleState::working;
    } else {
      t.increment.setZero();
      t.fault = FaultCode::compensator;
      latch_.raise(t.fault);
    }
    for (int k = 0; k < 3; ++k) channels_.set(ch_spot_[k], te.spot_base_mm[k]);
  }

  // No usable measurement: nothing commanded; a stateful compensator learns that it holds, and
  // one that fails even then is faulty.
  void hold(const sdk::CycleContext& ctx, Tick& t) {
    ++invalid_cycles_;
    sdk::CompensatorInput in;
    in.measurement_valid = false;
    in.period_s = ctx.period_s;
    sdk::Vec3 ignored;
    if (sdk::failed(compensator_->compensate(in, ignored))) {
      t.fault = FaultCode::compensator;
      latch_.raise(t.fault);
    }
    for (int k = 0; k < 3; ++k) channels_.set(ch_spot_[k], sdk::kNaN);
  }

  // A latched fault commands nothing; its onset and its end are logged (through the event queue).
  void supervise_faults(const sdk::CycleContext& ctx, Tick& t, FaultCode was, sdk::ModuleOutput& out) {
    const FaultCode fault = latch_.active();
    if (fault != FaultCode::none) {
      out.correction = sdk::Correction::zero();
      out.state = sdk::ModuleState::fault;
      t.increment.setZero();
      ++fault_cycles_;
      ++fault_cycles_by_code_[static_cast<std::size_t>(fault)];
      if (t.fault != FaultCode::none) fault_sensor_ = t.fault_sensor;
    } else {
      fault_sensor_ = 0;
    }
    if (was == FaultCode::none && fault != FaultCode::none) {
      ++fault_onsets_;
      // From the sensor that caused it (its instance name), else from the module.
      const char* source = t.fault_sensor > 0 ? sensor_instances_[t.fault_sensor - 1].c_str() : name_.c_str();
      events_.post({ctx.now_ns, sdk::EventLevel::warn, source, fault_onset_message(fault)});
    } else if (was != FaultCode::none && fault == FaultCode::none) {
      events_.post({ctx.now_ns, sdk::EventLevel::info, name_.c_str(), fault_cleared_message(was),
                    static_cast<double>(recover_cycles_)});
    }
  }

  // Square: the measured tilt within tolerance for square_cycles cycles in a row; then the
  // module's channels of this cycle.
  void publish(const Tick& t, const sdk::ModuleOutput& out) {
    const bool within = t.usable && std::abs(t.est.theta_rx_rad) <= square_tol_rad_[0] &&
                        std::abs(t.est.theta_ry_rad) <= square_tol_rad_[1];
    square_run_ = within ? square_run_ + 1 : 0;
    const bool square = square_run_ >= square_cycles_;
    if (square) ++square_total_;
    channels_.set(ch_valid_, t.usable ? 1.0 : 0.0);
    channels_.set(ch_square_, square ? 1.0 : 0.0);
    channels_.set(ch_state_, static_cast<double>(out.state));
    channels_.set(ch_fault_, static_cast<double>(latch_.active()));
    channels_.set(ch_fault_sensor_, static_cast<double>(fault_sensor_));
    channels_.set(ch_err_rx_, sdk::rad2deg(t.err.x()));
    channels_.set(ch_err_ry_, sdk::rad2deg(t.err.y()));
    channels_.set(ch_inc_rx_, sdk::rad2deg(t.increment.x()));
    channels_.set(ch_inc_ry_, sdk::rad2deg(t.increment.y()));
  }

  // Sensors, mounted where the config says; every sensor is tried, so that one pass reports
  // each one's errors.
  void create_sensors(const sdk::CreateContext& ctx, const std::string& prefix) {
    sdk::ConfigErrorCollector sensor_errors;
    for (const auto& s : layout_.sensors) {
      const std::string inst = prefix + "." + s.name;
      sensor_errors.collect([&] {
        auto sensor = ctx.factory.create<sdk::DistanceSensor>(s.plugin, inst, s.params);
        if (!sensor) s.entry.fail("plugin", inst + ": '" + s.plugin + "' is not a sensor plugin");
        const sdk::SensorMount mount{s.name, layout_.flange_T_module * s.module_T_sensor, s.module_T_sensor};
        if (const auto r = sensor->mount(mount); sdk::failed(r))
          s.entry.fail("plugin", inst + ": refused its mount (" + std::string(sdk::to_string(r)) + ")");
        sensors_.push_back(std::move(sensor));
        sensor_instances_.push_back(inst);  // stable: the source of the sensor's fault events
      });
    }
    sensor_errors.throw_if_any();
    sample_threw_.assign(sensors_.size(), 0);
  }

  // The primary estimator and the shadows, each told the layout, the drilling point and the
  // sensors' repeatability; a layout one cannot use is an error at its `plugin:` key.
  void create_estimators(const sdk::CreateContext& ctx, const std::string& prefix) {
    const sdk::Params& p = ctx.params;
    const auto beams = layout_.beams();
    std::vector<double> noise_std_mm;
    for (const auto& s : sensors_) noise_std_mm.push_back(s->spec().noise_std_mm);
    auto make_estimator = [&](const sdk::Params& e, const std::string& inst_prefix) {
      const auto s = read_sub(e, inst_prefix);
      auto est = ctx.factory.create<sdk::Estimator>(s.plugin, s.instance, s.params);
      std::string why;
      if (layout_.drill_point_mm)
        if (const auto r = est->set_drill_point(*layout_.drill_point_mm, &why); sdk::failed(r))
          e.fail("plugin", "estimator '" + s.plugin + "' cannot give the normal at drill_point_mm: " +
                               (why.empty() ? std::string(sdk::to_string(r)) : why));
      if (const auto r = est->set_geometry(beams, &why); sdk::failed(r))
        e.fail("plugin", "estimator '" + s.plugin + "' cannot use this sensor layout: " +
                             (why.empty() ? std::string(sdk::to_string(r)) : why));
      if (const auto r = est->set_noise(noise_std_mm); sdk::failed(r))
        e.fail("plugin",
               "estimator '" + s.plugin + "' refused the sensors' noise (" + std::string(sdk::to_string(r)) + ")");
      return std::make_pair(std::move(est), s.plugin);
    };
    estimator_ = make_estimator(p.child("estimator"), prefix + ".estimator").first;
    if (p.has("shadow_estimators")) {
      for (const auto& e : p.list("shadow_estimators")) {
        auto [est, plugin] = make_estimator(e, prefix + ".shadow");
        shadows_.push_back(std::move(est));
        shadow_names_.push_back(e.string_or("name", plugin));
      }
    }
  }

  // Against a simulated part (a world offering "sim_world"), at set-up only: what the primary
  // estimator reads there with perfect sensors and the tool square at the drilling point. Beyond
  // the square tolerance the loop would turn a square tool off the normal: a warning (logged, and
  // in the report, which `mint check` shows), naming the fixes. The loop never reads the world.
  void check_principle_error(const sdk::CreateContext& ctx, const std::array<double, 2>& tol_deg) {
    const auto* world = ctx.services.find<sdk::SimWorld>();
    if (!world || sensors_.empty()) return;
    const sdk::Beam s1 = layout_.sensors[0].beam();
    const sdk::SensorSpec spec = sensors_[0]->spec();
    const double standoff = s1.origin_mm.z() + 0.5 * (spec.range_near_mm + spec.range_far_mm) * s1.direction.z();
    const sdk::Vec3 drill = layout_.drill_point_mm.value_or(sdk::Vec3(s1.origin_mm.x(), s1.origin_mm.y(), 0));
    // A second instance of the primary estimator, so that the loop's own sees no extra call.
    const auto entry = read_sub(ctx.params.child("estimator"), name_ + ".estimator");
    auto est = ctx.factory.create<sdk::Estimator>(entry.plugin, entry.instance + ".check", entry.params);
    if (layout_.drill_point_mm && sdk::failed(est->set_drill_point(*layout_.drill_point_mm))) return;
    if (sdk::failed(est->set_geometry(layout_.beams()))) return;
    const PrincipleError e = principle_error(*est, layout_.beams(), drill, standoff,
                                             [world](const sdk::Beam& b) { return world->cast_in_target_mm(b); });
    if (!e.ok) return;  // e.g. the part is not where the sensors look: the dry run says so
    const double rx = std::abs(sdk::rad2deg(e.rx_rad)), ry = std::abs(sdk::rad2deg(e.ry_rad));
    if (rx <= tol_deg[0] && ry <= tol_deg[1]) return;
    check_warning_ = fmt::format(
        "on the simulated part this layout reads a tilt of ({:.3f}, {:.3f}) deg with the tool square at the drilling "
        "point ({}, {}) mm (its principle error, from the skin's curvature), beyond square_tolerance_deg [{}, {}]: "
        "the loop would turn a square tool off the normal. Fixes: the drilling point at the layout's centre with a "
        "symmetric layout (drill_point_mm; a ring of 4 or more sensors), surface_fit with the part's radius (model: "
        "cylinder or sphere, radius_mm), or a smaller spot radius (mint budget CONFIG shows each)",
        rx, ry, drill.x(), drill.y(), tol_deg[0], tol_deg[1]);
    ctx.log.warn("{}: {}", name_, check_warning_);
  }

  // Eq. 7 wants FIST "at the time of the measurement": a sensor with a response time reports
  // the surface as it was about that long ago, so the distances are paired with the flange
  // pose of then. Without this the loop acts on stale geometry and overshoots.
  void read_measurement_delay(const sdk::Params& p, std::int64_t period_ns) {
    double slowest_ms = 0;
    for (const auto& s : sensors_) slowest_ms = std::max(slowest_ms, s->spec().response_time_ms);
    const double delay_ms = p.number_or("measurement_delay_ms", slowest_ms);
    const double period_ms = static_cast<double>(period_ns) * 1e-6;
    measurement_delay_cycles_ = static_cast<std::size_t>(std::lround(delay_ms / period_ms));
    if (measurement_delay_cycles_ >= kHistory)
      p.fail("measurement_delay_ms", "at most " + std::to_string(kHistory - 1) + " cycles (" +
                                         std::to_string((kHistory - 1) * period_ms) + " ms) are kept");
  }

  // Channels (module frame S unless the name says BASE).
  void add_channels(sdk::Channels& ch, const std::string& prefix) {
    est_ch_.add(ch, prefix + ".", true);
    raw_ch_.add(ch, prefix + ".raw_");
    for (const auto& n : shadow_names_) shadow_ch_.emplace_back().add(ch, prefix + ".shadow." + n + ".");
    ch_valid_ = ch.add(prefix + ".valid");
    ch_square_ = ch.add(prefix + ".square");
    ch_state_ = ch.add(prefix + ".state");
    ch_fault_ = ch.add(prefix + ".fault");
    ch_fault_sensor_ = ch.add(prefix + ".fault_sensor");
    {  // summary.json channel_codes: the names behind <module>.fault, .fault_sensor and .state
      std::vector<sdk::Channels::CodeName> causes;
      for (int c = 0; c <= static_cast<int>(FaultCode::compensator); ++c)
        causes.push_back({c, to_string(static_cast<FaultCode>(c))});
      ch.name_codes(ch_fault_, std::move(causes));
      std::vector<sdk::Channels::CodeName> sensors{{0, "none"}};
      for (std::size_t k = 0; k < layout_.sensors.size(); ++k)
        sensors.push_back({static_cast<int>(k + 1), layout_.sensors[k].name});
      ch.name_codes(ch_fault_sensor_, std::move(sensors));
      std::vector<sdk::Channels::CodeName> states;
      for (int st = 0; st <= static_cast<int>(sdk::ModuleState::fault); ++st)
        states.push_back({st, sdk::to_string(static_cast<sdk::ModuleState>(st))});
      ch.name_codes(ch_state_, std::move(states));
    }
    ch_err_rx_ = ch.add(prefix + ".err_rx_deg");
    ch_err_ry_ = ch.add(prefix + ".err_ry_deg");
    ch_inc_rx_ = ch.add(prefix + ".inc_rx_deg");
    ch_inc_ry_ = ch.add(prefix + ".inc_ry_deg");
    for (int k = 0; k < 3; ++k) ch_spot_[k] = ch.add(prefix + ".spot_" + "xyz"[k] + "_mm");
    for (std::size_t i = 0; i < sensors_.size(); ++i)
      ch_filtered_.push_back(ch.add(prefix + "." + layout_.sensors[i].name + ".filtered_mm"));
  }

  static bool estimate(sdk::Estimator& e, std::span<const double> d, sdk::PlaneEstimate& out) {
    // A "valid" estimate with a non-finite normal or angle is not one.
    return sdk::succeeded(e.estimate(d, out)) && out.valid && out.normal.allFinite() &&
           std::isfinite(out.theta_rx_rad) && std::isfinite(out.theta_ry_rad) && out.origin_mm.allFinite();
  }

  // `fault_detection:` (docs/safety.md). The checks of the sensor's own status, of finite values
  // and of the measuring range are always on; stuck and jump need figures of the installation.
  void read_fault_detection(const sdk::Params& p, std::int64_t period_ns) {
    const sdk::Params fd = p.child_or_empty("fault_detection");
    fd.reject_unknown_keys({"stuck_cycles", "max_rate_mm_s", "max_age_ms", "recover_cycles"});
    DetectorSettings s;
    s.stuck_cycles = static_cast<int>(fd.has("stuck_cycles") ? fd.integer("stuck_cycles") : 0);
    if (s.stuck_cycles < 0 || s.stuck_cycles == 1 || s.stuck_cycles > 100000)
      fd.fail("stuck_cycles", "expected 0 (off) or 2..100000 cycles");
    s.max_rate_mm_s = fd.has("max_rate_mm_s") ? fd.number_in("max_rate_mm_s", 0.0, 1e7) : 0.0;
    const double period_ms = static_cast<double>(period_ns) * 1e-6;
    const double max_age_ms = fd.has("max_age_ms") ? fd.number_in("max_age_ms", 0.0, 10'000.0) : 1.5 * period_ms;
    s.max_age_ns = static_cast<sdk::TimeNs>(max_age_ms * 1e6);
    const auto recover = fd.has("recover_cycles") ? fd.integer("recover_cycles") : 5;
    if (recover < 1 || recover > 100000) fd.fail("recover_cycles", "expected 1..100000 cycles");
    recover_cycles_ = static_cast<int>(recover);
    latch_ = FaultLatch(recover_cycles_);
    for (std::size_t i = 0; i < sensors_.size(); ++i) {
      const sdk::SensorSpec spec = sensors_[i]->spec();
      DetectorSettings si = s;
      si.range_near_mm = spec.range_near_mm;
      si.range_far_mm = spec.range_far_mm;
      detectors_[i] = SensorFaultDetector(si);
    }
  }

  void push_history(const sdk::Pose& sent) noexcept { history_.push(sent); }
  void push_fist(const sdk::Pose& fist) noexcept { fist_history_.push(fist); }
  const sdk::Pose& fist_at_measurement() const noexcept {
    if (fist_history_.empty()) return kIdentity;
    return fist_history_.ago(std::min(measurement_delay_cycles_, fist_history_.size() - 1));
  }

  // The increments not yet in FSOLL, oldest first, per the in-flight policy. With a transport
  // delay of d cycles an increment sent at tick k shows in FSOLL from tick k + d on, so at tick i
  // the d - 1 increments of ticks i-d+1 .. i-1 are in flight (docs/conventions.md).
  std::span<const sdk::Pose> in_flight(int delay_cycles) noexcept {
    std::size_t k = delay_cycles > 1 ? static_cast<std::size_t>(delay_cycles - 1) : 0;
    if (inflight_ == InflightPolicy::last) k = std::min<std::size_t>(k, 1);
    if (inflight_ == InflightPolicy::none) k = 0;
    return history_.last(std::min(k, history_.size()));
  }

  std::string name_;
  sdk::Channels& channels_;
  sdk::EventSink& events_;
  Layout layout_;
  std::vector<sdk::Owned<sdk::DistanceSensor>> sensors_;
  sdk::Owned<sdk::Filter> filter_{nullptr, sdk::PluginDeleter{}};
  sdk::Owned<sdk::Estimator> estimator_{nullptr, sdk::PluginDeleter{}};
  std::vector<sdk::Owned<sdk::Estimator>> shadows_;
  std::vector<std::string> shadow_names_;
  sdk::Owned<sdk::Compensator> compensator_{nullptr, sdk::PluginDeleter{}};
  InflightPolicy inflight_ = InflightPolicy::all;
  bool pivot_about_spot_ = true;
  std::array<double, 2> square_tol_rad_{};
  std::int64_t square_cycles_ = 0;  // set from kParams (its default lives there)

  // Cycle state, all fixed size.
  std::array<sdk::DistanceSample, sdk::kMaxSensors> raw_{}, filtered_{};
  std::array<double, sdk::kMaxSensors> distances_{}, raw_distances_{};
  static constexpr std::size_t kHistory = 16;
  static inline const sdk::Pose kIdentity = sdk::Pose::Identity();
  // What the core sent (newest last) and FIST, per cycle.
  sdk::History<sdk::Pose, kHistory> history_{kIdentity}, fist_history_{kIdentity};
  std::size_t measurement_delay_cycles_ = 0;
  std::int64_t square_run_ = 0;
  std::array<SensorFaultDetector, sdk::kMaxSensors> detectors_{};
  FaultLatch latch_{};
  int recover_cycles_ = 5;
  std::size_t fault_sensor_ = 0;
  std::uint64_t fault_cycles_ = 0, fault_onsets_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(FaultCode::compensator) + 1> fault_cycles_by_code_{};
  std::vector<std::uint64_t> sample_threw_;    // per sensor: sample() threw
  std::vector<std::string> sensor_instances_;  // "perp.S1", ...
  std::uint64_t cycles_ = 0, invalid_cycles_ = 0, estimator_failures_ = 0, square_total_ = 0;
  std::string check_warning_;  // the set-up check's finding, for the report (check_principle_error)

  EstimateChannels est_ch_, raw_ch_;
  std::vector<EstimateChannels> shadow_ch_;
  sdk::OwnedChannel ch_fault_, ch_fault_sensor_;
  sdk::OwnedChannel ch_valid_, ch_square_, ch_state_, ch_err_rx_, ch_err_ry_, ch_inc_rx_, ch_inc_ry_;
  std::array<sdk::OwnedChannel, 3> ch_spot_{};
  std::vector<sdk::OwnedChannel> ch_filtered_;
};

}  // namespace mint::perpendicularity

MINT_PLUGIN(mint::perpendicularity::Perpendicularity, "perpendicularity", "0.1.0",
            "Tilts the end-effector square to the surface from three or more distance sensors (COBEM-2017-0994)")
