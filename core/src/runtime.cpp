#include <mint/core/runtime.hpp>

#include <mint/core/arbitration.hpp>
#include <mint/core/clock.hpp>
#include <mint/core/event_queue.hpp>
#include <mint/core/limits.hpp>
#include <mint/core/plugin_host.hpp>
#include <mint/core/realtime.hpp>
#include <mint/core/recorder.hpp>
#include <mint/core/scheduler.hpp>
#include <mint/core/stats.hpp>
#include <mint/core/watchdog.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/module.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/world.hpp>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace mint::core {

std::uint64_t instance_seed(std::uint64_t run_seed, std::string_view instance) noexcept {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
  for (char c : instance) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::uint64_t z = run_seed + 0x9e3779b97f4a7c15ull * (h | 1);  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

sdk::Owned<sdk::World> create_world(PluginHost& host, const RunConfig& cfg) {
  if (!cfg.world) return sdk::Owned<sdk::World>(nullptr, sdk::PluginDeleter{});
  const PluginEntry& w = *cfg.world;
  return sdk::owned_cast<sdk::World>(host.create(sdk::World::kKind, w.plugin, w.instance, w.params, cfg.robot.instance));
}

namespace {

// Collects a plugin's end-of-run figures into a JSON object.
class JsonReport final : public sdk::ReportSink {
 public:
  explicit JsonReport(nlohmann::json& j) : j_(j) {}
  void number(std::string_view key, double value) override {
    j_[std::string(key)] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  }
  void text(std::string_view key, std::string_view value) override { j_[std::string(key)] = std::string(value); }

 private:
  nlohmann::json& j_;
};

nlohmann::json timing_json(const LatencyStats::Summary& s) {
  return {{"count", s.count}, {"p50_us", s.p50}, {"p99_us", s.p99}, {"p999_us", s.p999}, {"max_us", s.max},
          {"mean_us", s.mean}};
}

}  // namespace

struct Runtime::Impl {
  RunConfig cfg;
  PluginHost host;
  std::shared_ptr<spdlog::logger> log;
  EventQueue& events;
  sdk::Channels& channels;

  // Declaration order matters (destruction runs backwards): the modules and the sensors they own
  // go before the robot, and all of them before the world, whose services they use.
  sdk::Owned<sdk::World> world{nullptr, sdk::PluginDeleter{}};
  sdk::Owned<sdk::RobotInterface> robot{nullptr, sdk::PluginDeleter{}};
  std::vector<sdk::Owned<sdk::Module>> modules;
  std::vector<std::string> module_names;
  std::vector<sdk::DofSet> claims;  // per module: its `claims:` or its own declaration

  static sdk::CycleInfo cycle_info(const RunConfig& c) {
    sdk::CycleInfo ci;
    ci.period_ns = c.cycle.period_ns;
    ci.clock = c.cycle.clock;
    ci.seed = c.cycle.seed;
    return ci;
  }

  Impl(RunConfig c, PluginLoader& l)
      : cfg(std::move(c)),
        host(l, cycle_info(cfg), default_logger()),
        log(default_logger()),
        events(host.events()),
        channels(host.channels()) {
    world = create_world(host, cfg);
    robot = create<sdk::RobotInterface>(cfg.robot);
    for (const auto& m : cfg.modules) {
      modules.push_back(create<sdk::Module>(m));
      module_names.push_back(m.instance);
    }
    for (std::size_t i = 0; i < modules.size(); ++i)
      claims.push_back(cfg.modules[i].claims.value_or(modules[i]->claims()));
    check_claims(cfg.modules, claims);
  }

  template <class T>
  sdk::Owned<T> create(const PluginEntry& e) {
    auto p = host.create(T::kKind, e.plugin, e.instance, e.params);
    return sdk::owned_cast<T>(std::move(p));
  }
};

Runtime::Runtime(RunConfig config, PluginLoader& loader) : impl_(std::make_unique<Impl>(std::move(config), loader)) {}
Runtime::~Runtime() = default;

const RunConfig& Runtime::config() const { return impl_->cfg; }
const sdk::Channels& Runtime::channels() const { return impl_->channels; }
sdk::World* Runtime::world() { return impl_->world.get(); }
sdk::RobotInterface& Runtime::robot() { return *impl_->robot; }
std::size_t Runtime::module_count() const { return impl_->modules.size(); }

std::vector<std::string> Runtime::describe() const {
  const auto& c = impl_->cfg;
  std::vector<std::string> out;
  out.push_back("config:  " + c.file);
  out.push_back(fmt::format("cycle:   period {} ms, clock {}, seed {}", static_cast<double>(c.cycle.period_ns) * 1e-6,
                            to_string(c.cycle.clock), c.cycle.seed));
  out.push_back(fmt::format("limits:  step {} deg / {} mm, step change {} deg / {} mm, total {} deg / {} mm",
                            sdk::rad2deg(c.limits.max_step_rotation_rad), c.limits.max_step_translation_mm,
                            sdk::rad2deg(c.limits.max_step_change_rotation_rad),
                            c.limits.max_step_change_translation_mm,
                            sdk::rad2deg(c.limits.max_total_rotation_rad), c.limits.max_total_translation_mm));
  for (const auto& line : impl_->host.created()) out.push_back("plugin:  " + line);
  for (std::size_t i = 0; i < impl_->modules.size(); ++i)
    out.push_back(fmt::format("claims:  {}: {}{}", impl_->module_names[i], to_string(impl_->claims[i]),
                              c.modules[i].claims ? " (claims: in the file)" : ""));
  out.push_back(fmt::format("record:  {} channels", impl_->channels.size()));
  return out;
}

RunResult Runtime::run(const RunOptions& opt) {
  Impl& m = *impl_;
  const auto& cfg = m.cfg;
  RunResult res;
  if (opt.quiet) m.log->set_level(spdlog::level::warn);

  // Core channels, then freeze the table: from here on nothing is added.
  const sdk::ChannelId ch_cycle_us = m.channels.add("core.cycle_us");
  const sdk::ChannelId ch_limited = m.channels.add("core.limited");
  const sdk::ChannelId ch_valid = m.channels.add("core.robot_valid");
  const sdk::ChannelId ch_fault = m.channels.add("core.fault");            // CoreFault of this tick
  const sdk::ChannelId ch_fault_module = m.channels.add("core.fault_module");  // 1-based, 0 = none
  const sdk::ChannelId ch_cmd[6] = {m.channels.add("core.cmd_x_mm"),  m.channels.add("core.cmd_y_mm"),
                                    m.channels.add("core.cmd_z_mm"),  m.channels.add("core.cmd_rx_deg"),
                                    m.channels.add("core.cmd_ry_deg"), m.channels.add("core.cmd_rz_deg")};
  // Per module: the DOFs removed from its increment this tick (bits x=1 .. rz=32; arbitration.hpp).
  std::vector<sdk::ChannelId> ch_masked;
  for (const auto& n : m.module_names) ch_masked.push_back(m.channels.add("core.masked." + n));
  m.channels.freeze();
  std::vector<ModuleArbitration> arbitration(m.modules.size());
  for (std::size_t i = 0; i < m.modules.size(); ++i) {
    arbitration[i].name = m.module_names[i];
    arbitration[i].claims = to_string(m.claims[i]);
  }

  std::filesystem::create_directories(opt.out_dir);
  res.csv = opt.out_dir / "run.csv";
  res.summary = opt.out_dir / "summary.json";
  std::vector<std::string> columns{"time_s"};
  columns.insert(columns.end(), m.channels.names().begin(), m.channels.names().end());
  Recorder recorder(res.csv, columns);
  std::vector<double> row(columns.size(), sdk::kNaN);

  const double period_s = static_cast<double>(cfg.cycle.period_ns) * 1e-9;
  std::uint64_t max_cycles = ~0ull;
  if (opt.stop_after.cycles) max_cycles = *opt.stop_after.cycles;
  if (opt.stop_after.duration_s)
    max_cycles = std::min<std::uint64_t>(max_cycles, static_cast<std::uint64_t>(std::llround(*opt.stop_after.duration_s / period_s)));
  const bool length_known = max_cycles != ~0ull;

  // Preallocated statistics: 65 536 samples per stage, a reservoir beyond (docs/performance.md:
  // larger buffers made RSS grow page by page for hours, which reads like a leak).
  const std::size_t stat_capacity = static_cast<std::size_t>(std::min<std::uint64_t>(max_cycles, 1u << 16));
  LatencyStats st_receive(stat_capacity), st_send(stat_capacity), st_cycle(stat_capacity), st_jitter(stat_capacity);
  std::vector<LatencyStats> st_modules;
  st_modules.reserve(m.modules.size());
  for (std::size_t i = 0; i < m.modules.size(); ++i) st_modules.emplace_back(stat_capacity);

  // Housekeeping thread: turns cycle events into log lines, off the real-time path.
  std::atomic<bool> housekeeping_run{true};
  std::thread housekeeping([&] {
    while (housekeeping_run.load(std::memory_order_acquire)) {
      m.events.drain(*m.log);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    m.events.drain(*m.log);
  });

  // Per-module fault supervision. A module without budget_us gets one period on a real clock and
  // none offline (there wall time says nothing about the run, and results must not depend on it).
  std::vector<ModuleFaults> faults(m.modules.size());
  std::vector<std::int64_t> budget_ns(m.modules.size(), 0);
  std::vector<char> module_active(m.modules.size(), 1);
  for (std::size_t i = 0; i < m.modules.size(); ++i) {
    faults[i].name = m.module_names[i];
    faults[i].policy = cfg.modules[i].on_fault;
    budget_ns[i] = cfg.modules[i].budget_ns > 0 ? cfg.modules[i].budget_ns
                   : cfg.cycle.clock == sdk::ClockKind::offline ? 0
                                                               : cfg.cycle.period_ns;
  }
  std::size_t stopping_module = m.modules.size();  // the module whose on_fault: stop ended the run
  CoreFault stopping_fault = CoreFault::none;

  // Stage names for the watchdog (stable for the whole run).
  std::vector<std::string> stage_names;
  stage_names.reserve(m.modules.size() + 2);
  stage_names.push_back(cfg.robot.instance + ".receive");
  for (const auto& n : m.module_names) stage_names.push_back(n + ".update");
  stage_names.push_back(cfg.robot.instance + ".send");
  const std::int64_t receive_allowance_ns =
      cfg.cycle.watchdog_ns + (cfg.cycle.clock == sdk::ClockKind::robot ? cfg.cycle.robot_timeout_ns : 0);
  // The trip runs on the watchdog's thread: the robot interface's stop() is documented as safe
  // to call from there while the cycle thread is stuck elsewhere.
  Watchdog watchdog(
      std::max<std::int64_t>(cfg.cycle.watchdog_ns / 6, 250'000), 1'000'000'000,
      [&](const char* stage, std::int64_t late_ns) {
        res.watchdog_detect_ms = static_cast<double>(late_ns + cfg.cycle.watchdog_ns) * 1e-6;
        m.log->error("watchdog: {} has not returned {:.1f} ms after its deadline ({} ms); sending Stop to {}",
                     stage, static_cast<double>(late_ns) * 1e-6, static_cast<double>(cfg.cycle.watchdog_ns) * 1e-6,
                     cfg.robot.instance);
        const sdk::Result r = m.robot->stop();
        if (sdk::failed(r)) m.log->error("watchdog: {}.stop() returned {}", cfg.robot.instance, sdk::to_string(r));
      },
      [&](const char* stage) {
        m.log->critical("watchdog: {} still has not returned 1 s after Stop; ending the process (run.csv holds "
                        "every row flushed so far, summary.json is not written)",
                        stage);
        m.log->flush();
        std::fflush(nullptr);
        std::_Exit(1);
      });

  auto fail_activation = [&](const std::string& who, sdk::Result r) {
    housekeeping_run = false;
    housekeeping.join();
    throw std::runtime_error(who + ": activate() returned " + std::string(sdk::to_string(r)));
  };
  if (m.world)
    if (const auto r = m.world->activate(); sdk::failed(r)) fail_activation(cfg.world->instance, r);
  if (const auto r = m.robot->activate(); sdk::failed(r)) fail_activation(cfg.robot.instance, r);
  for (std::size_t i = 0; i < m.modules.size(); ++i)
    if (const auto r = m.modules[i]->activate(); sdk::failed(r)) fail_activation(m.module_names[i], r);

  if (cfg.cycle.clock != sdk::ClockKind::offline) {
    for (const auto& w : apply_realtime({cfg.cycle.realtime.priority, cfg.cycle.realtime.cpu,
                                         cfg.cycle.realtime.lock_memory}))
      m.log->warn("realtime: {}", w);
  }

  MonotonicClock mono;
  PeriodicScheduler scheduler(mono, cfg.cycle.period_ns);
  const sdk::RobotLimits robot_limits = m.robot->limits();
  CorrectionLimiter limiter(cfg.limits);
  sdk::RobotState state;
  sdk::CycleContext ctx;
  ctx.period_s = period_s;
  ctx.robot = &state;
  ctx.limits = robot_limits;
  const std::uint64_t progress_every = length_known ? std::max<std::uint64_t>(1, max_cycles / 100) : 5000;
  const auto wall_start = std::chrono::steady_clock::now();
  sdk::TimeNs last_packet_ns = -1;

  if (cfg.cycle.clock == sdk::ClockKind::realtime) scheduler.start();
  watchdog.start();
  std::uint64_t tick = 0;
  bool world_ended = false;
  res.stop_reason = "completed";
  for (; tick < max_cycles; ++tick) {
    if (opt.tick_hook) opt.tick_hook(tick, opt.tick_hook_user);
    if (opt.stop_flag && opt.stop_flag->load(std::memory_order_relaxed)) {
      res.stop_reason = "interrupted";
      break;
    }
    if (cfg.cycle.clock == sdk::ClockKind::realtime) {
      const TickTiming t = scheduler.wait_next();
      st_jitter.add(static_cast<double>(t.lateness_ns) * 1e-3);
    }
    const sdk::TimeNs t0 = mono.now_ns();
    watchdog.arm(stage_names.front().c_str(), receive_allowance_ns);
    const sdk::Result rr = m.robot->receive(cfg.cycle.robot_timeout_ns, state);
    const sdk::TimeNs t1 = mono.now_ns();
    if (watchdog.tripped()) break;
    if (rr == sdk::Result::stopped) {
      res.stop_reason = "robot stopped (" + cfg.robot.instance + ")";
      break;
    }
    if (cfg.cycle.clock == sdk::ClockKind::robot && rr == sdk::Result::timeout) {
      // The robot paces the loop: no packet, no cycle. There is nothing to answer, so the
      // modules are not run and nothing is sent or recorded; the tick still counts toward the
      // run's length so a controller that never comes cannot hold the run forever.
      ++res.robot_timeouts;
      continue;
    }
    // The world follows the robot's reported state (also an invalid one: docs/simulation.md).
    if (m.world) {
      const sdk::Result wr = m.world->advance(state);
      if (wr == sdk::Result::stopped) {
        res.stop_reason = "world ended (" + cfg.world->instance + ")";
        world_ended = true;
        break;
      }
      if (sdk::failed(wr)) {
        ++res.world_errors;
        m.events.post({t1, sdk::EventLevel::warn, "core", "world advance failed (result {})", static_cast<double>(wr), 0});
      }
    }
    if (sdk::failed(rr)) {
      ++res.robot_errors;
      state.valid = false;
      m.events.post({t1, sdk::EventLevel::warn, "core", "robot receive failed (result {})", static_cast<double>(rr), 0});
    }
    if (cfg.cycle.clock == sdk::ClockKind::robot && sdk::succeeded(rr)) {
      if (last_packet_ns >= 0)
        st_jitter.add(std::abs(static_cast<double>(t1 - last_packet_ns - cfg.cycle.period_ns)) * 1e-3);
      last_packet_ns = t1;
    }
    ctx.tick = tick;
    ctx.now_ns = cfg.cycle.clock == sdk::ClockKind::offline ? static_cast<sdk::TimeNs>(tick) * cfg.cycle.period_ns : t1;

    sdk::Pose merged = sdk::Pose::Identity();
    bool stop_requested = false;
    CoreFault tick_fault = state.valid ? CoreFault::none : CoreFault::robot_invalid;
    std::size_t fault_module = 0;
    sdk::TimeNs tm = t1;
    for (std::size_t i = 0; i < m.modules.size(); ++i) {
      m.channels.set(ch_masked[i], 0.0);
      if (!module_active[i]) continue;
      sdk::ModuleOutput out;
      watchdog.arm(stage_names[1 + i].c_str(), cfg.cycle.watchdog_ns);
      const sdk::Result r = m.modules[i]->update(ctx, out);
      const sdk::TimeNs tn = mono.now_ns();
      if (watchdog.tripped()) break;
      const sdk::TimeNs took_ns = tn - tm;
      st_modules[i].add(static_cast<double>(took_ns) * 1e-3);
      const bool overran = budget_ns[i] > 0 && took_ns > budget_ns[i];
      tm = tn;
      CoreFault f = CoreFault::none;
      if (r == sdk::Result::plugin_threw) f = CoreFault::module_threw;
      else if (sdk::failed(r)) f = CoreFault::module_error;
      else if (overran) f = CoreFault::module_overrun;
      else if (!out.correction.delta.matrix().allFinite() ||
               std::abs(out.correction.delta.linear().determinant() - 1.0) > 1e-6 || !out.pivot.matrix().allFinite() ||
               std::abs(out.pivot.linear().determinant() - 1.0) > 1e-6)
        f = CoreFault::module_invalid;
      if (f == CoreFault::none) {
        if (out.state == sdk::ModuleState::fault) {
          // The module's own detectors: it should have sent zero; make sure.
          if (tick_fault == CoreFault::none) {
            tick_fault = CoreFault::module_fault;
            fault_module = i + 1;
          }
          continue;
        }
        // Only what the module claims, named in its pivot frame (docs/architecture.md).
        const Masked mk = mask_to_claims(out.correction.delta, out.pivot, m.claims[i]);
        if (!mk.removed.empty()) {
          ModuleArbitration& a = arbitration[i];
          ++a.masked_ticks;
          a.max_removed_mm = std::max(a.max_removed_mm, mk.translation_mm);
          a.max_removed_deg = std::max(a.max_removed_deg, sdk::rad2deg(mk.rotation_rad));
          m.channels.set(ch_masked[i], static_cast<double>(mk.removed.bits()));
        }
        merged = merged * out.correction.delta;
        stop_requested = stop_requested || out.correction.stop_requested;
        continue;
      }
      // A plugin fault: counted, logged off the cycle, the whole tick commands nothing.
      tick_fault = f;
      fault_module = i + 1;
      ModuleFaults& mf = faults[i];
      if (f == CoreFault::module_overrun) {
        ++mf.overruns;
        ++res.module_overruns;
        m.events.post({tn, sdk::EventLevel::warn, m.module_names[i].c_str(),
                       "update took {} us, over its budget of {} us: zero correction", static_cast<double>(took_ns) * 1e-3,
                       static_cast<double>(budget_ns[i]) * 1e-3});
      } else {
        ++res.module_errors;
        ++(f == CoreFault::module_threw ? mf.threw : mf.errors);
        m.events.post({tn, sdk::EventLevel::warn, m.module_names[i].c_str(),
                       f == CoreFault::module_threw   ? "update threw (result {}): zero correction"
                       : f == CoreFault::module_error ? "update failed (result {}): zero correction"
                                                      : "correction not finite or not rigid (result {}): zero correction",
                       static_cast<double>(r), 0});
      }
      if (mf.policy == FaultPolicy::deactivate) {
        module_active[i] = 0;
        mf.deactivated = true;
        m.events.post({tn, sdk::EventLevel::error, m.module_names[i].c_str(),
                       "on_fault: deactivate: the module is no longer called", sdk::kNaN, sdk::kNaN});
      } else if (mf.policy == FaultPolicy::stop && stopping_module == m.modules.size()) {
        stopping_module = i;
        stopping_fault = f;
      }
    }
    if (watchdog.tripped()) break;
    if (tick_fault != CoreFault::none) merged.setIdentity();  // never command from bad data or a faulty plugin
    if (tick_fault != CoreFault::none) ++res.fault_ticks;
    const LimitOutcome lim = limiter.apply(merged);
    if (lim != LimitOutcome::within) ++res.limited_steps;
    sdk::Correction cmd;
    cmd.delta = merged;
    cmd.stop_requested = stop_requested;
    const sdk::TimeNs t2 = mono.now_ns();
    watchdog.arm(stage_names.back().c_str(), cfg.cycle.watchdog_ns);
    const sdk::Result sr = m.robot->send(cmd);
    watchdog.disarm();
    if (watchdog.tripped()) break;
    if (sdk::failed(sr)) {
      ++res.robot_errors;
      ctx.last_sent.setIdentity();
      limiter.not_sent();
    } else {
      limiter.commit(merged);
      ctx.last_sent = merged;
    }
    const sdk::TimeNs t3 = mono.now_ns();
    st_receive.add(static_cast<double>(t1 - t0) * 1e-3);
    st_send.add(static_cast<double>(t3 - t2) * 1e-3);
    const double cycle_us = static_cast<double>(t3 - t1) * 1e-3;
    st_cycle.add(cycle_us);
    if (t3 - t1 > cfg.cycle.period_ns) ++res.overruns;

    const Eigen::AngleAxisd aa(merged.linear());
    const sdk::Vec3 rv = aa.axis() * aa.angle();
    m.channels.set(ch_cycle_us, cycle_us);
    m.channels.set(ch_limited, lim == LimitOutcome::within ? 0.0 : 1.0);
    m.channels.set(ch_valid, state.valid ? 1.0 : 0.0);
    m.channels.set(ch_fault, static_cast<double>(static_cast<int>(tick_fault)));
    m.channels.set(ch_fault_module, static_cast<double>(fault_module));
    for (int k = 0; k < 3; ++k) {
      m.channels.set(ch_cmd[k], merged.translation()[k]);
      m.channels.set(ch_cmd[3 + k], sdk::rad2deg(rv[k]));
    }
    row[0] = static_cast<double>(ctx.now_ns) * 1e-9;
    std::copy(m.channels.data(), m.channels.data() + m.channels.size(), row.begin() + 1);
    // Offline time is simulated: waiting for the writer costs nothing real, and a complete
    // record is the point of the run. On a real clock a full queue drops (and counts) instead.
    if (cfg.cycle.clock == sdk::ClockKind::offline) recorder.push_wait(row.data());
    else recorder.push(row.data());

    if (stop_requested) {
      res.stop_reason = "a module requested stop";
      ++tick;
      break;
    }
    if (stopping_module < m.modules.size()) {
      res.stop_reason = "module " + m.module_names[stopping_module] + ": " +
                        (stopping_fault == CoreFault::module_overrun ? "update overran its budget"
                         : stopping_fault == CoreFault::module_threw   ? "update threw"
                         : stopping_fault == CoreFault::module_invalid ? "correction not finite or not rigid"
                                                                       : "update failed") +
                        " (on_fault: stop)";
      ++tick;
      break;
    }
    if (opt.on_progress && cfg.cycle.clock == sdk::ClockKind::offline && tick % progress_every == 0)
      opt.on_progress(length_known ? static_cast<double>(tick) / static_cast<double>(max_cycles) : sdk::kNaN, tick);
  }
  watchdog.disarm();
  if (watchdog.tripped()) {
    res.watchdog_tripped = true;
    res.stop_reason = fmt::format("watchdog: {} did not return within {} ms; the robot was sent Stop",
                                  watchdog.tripped_stage(), static_cast<double>(cfg.cycle.watchdog_ns) * 1e-6);
    m.log->error("{}", res.stop_reason);
  }
  watchdog.stop();
  if (opt.tick_hook) opt.tick_hook(RunOptions::kAfterLastTick, opt.tick_hook_user);
  res.cycles = tick;
  res.sim_time_s = static_cast<double>(tick) * period_s;
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (opt.on_progress && length_known) opt.on_progress(1.0, tick);

  // Shutdown: a zero correction, stop, deactivate; then flush everything. After a watchdog trip
  // the robot has been stopped already: nothing more is sent.
  if (!res.watchdog_tripped) {
    // A world that ended the run: Stop with this cycle's answer (RSI: zero and <Stop>1</Stop>).
    sdk::Correction last = sdk::Correction::zero();
    last.stop_requested = world_ended;
    m.robot->send(last);
    m.robot->stop();
  }
  for (auto it = m.modules.rbegin(); it != m.modules.rend(); ++it) (*it)->deactivate();
  m.robot->deactivate();
  if (m.world) m.world->deactivate();
  recorder.close();
  housekeeping_run = false;
  housekeeping.join();

  res.overruns += scheduler.overruns();
  res.missed_cycles = scheduler.missed_cycles();
  res.rows_written = recorder.rows_written();
  res.rows_dropped = recorder.rows_dropped();
  res.events_dropped = m.events.dropped();
  const auto jit = st_jitter.summary();
  res.jitter_p50_us = jit.p50;
  res.jitter_p99_us = jit.p99;
  res.jitter_max_us = jit.max;

  nlohmann::json j;
  j["config"] = cfg.file;
  j["clock"] = to_string(cfg.cycle.clock);
  j["period_ms"] = static_cast<double>(cfg.cycle.period_ns) * 1e-6;
  j["seed"] = cfg.cycle.seed;
  j["cycles"] = res.cycles;
  j["sim_time_s"] = res.sim_time_s;
  j["wall_time_s"] = res.wall_time_s;
  j["stop_reason"] = res.stop_reason;
  j["overruns"] = res.overruns;
  j["missed_cycles"] = res.missed_cycles;
  j["limited_steps"] = res.limited_steps;
  j["robot_errors"] = res.robot_errors;
  j["robot_timeouts"] = res.robot_timeouts;
  j["world_errors"] = res.world_errors;
  j["module_errors"] = res.module_errors;
  j["module_overruns"] = res.module_overruns;
  j["fault_ticks"] = res.fault_ticks;
  j["watchdog_tripped"] = res.watchdog_tripped;
  for (const auto& f : faults)
    j["module_faults"][f.name] = {{"on_fault", to_string(f.policy)}, {"threw", f.threw}, {"errors", f.errors},
                                  {"overruns", f.overruns}, {"deactivated", f.deactivated}};
  res.module_faults = faults;
  for (const auto& a : arbitration)
    j["arbitration"][a.name] = {{"claims", a.claims}, {"masked_ticks", a.masked_ticks},
                                {"max_removed_mm", a.max_removed_mm}, {"max_removed_deg", a.max_removed_deg}};
  res.arbitration = arbitration;
  j["rows_written"] = res.rows_written;
  j["rows_dropped"] = res.rows_dropped;
  j["events_dropped"] = res.events_dropped;
  j["jitter_us"] = timing_json(jit);
  auto add_stage = [&](const std::string& name, const LatencyStats& s) {
    const auto sum = s.summary();
    j["stages_us"][name] = timing_json(sum);
    res.stages.push_back({name, sum.p50, sum.p99, sum.max});
  };
  add_stage("cycle", st_cycle);
  add_stage(cfg.robot.instance + ".receive", st_receive);
  for (std::size_t i = 0; i < m.modules.size(); ++i) add_stage(m.module_names[i] + ".update", st_modules[i]);
  add_stage(cfg.robot.instance + ".send", st_send);
  if (m.world) {
    JsonReport r(j["plugins"][cfg.world->instance]);
    m.world->report(r);
  }
  {
    JsonReport r(j["plugins"][cfg.robot.instance]);
    m.robot->report(r);
  }
  for (std::size_t i = 0; i < m.modules.size(); ++i) {
    JsonReport r(j["plugins"][m.module_names[i]]);
    m.modules[i]->report(r);
  }
  std::ofstream(res.summary) << j.dump(2) << "\n";
  return res;
}

}  // namespace mint::core
