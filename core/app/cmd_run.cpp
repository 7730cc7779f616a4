// mint run: run the cycle, record every tick to DIR/run.csv, write DIR/summary.json.
#include "commands.hpp"

#include <fmt/core.h>

namespace mint::app {

void add_run_command(CLI::App& app, Action& action) {
  struct RunArgs {
    ConfigOptions cfg;
    std::string clock, duration, out = "runs/last";
    std::uint64_t cycles = 0;
    bool quiet = false;
  };
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "run the cycle and record every tick");
  add_config_options(*cmd, a->cfg);
  cmd->add_option("--clock", a->clock, "override cycle.clock")->check(CLI::IsMember({"realtime", "robot", "offline"}));
  cmd->add_option("--duration", a->duration, "stop after this long (10s, 500ms, 2min)")->check(duration_validator());
  cmd->add_option("--cycles", a->cycles, "stop after N cycles");
  cmd->add_option("--out", a->out, "output directory (run.csv, summary.json)");
  cmd->add_flag("--quiet", a->quiet, "no log lines");
  cmd->callback([&action, a] {
    action = [a] {
      SessionTweaks tw;
      if (!a->clock.empty()) tw.clock = parse_clock(a->clock);
      core::RunOptions opt;
      opt.out_dir = a->out;
      if (!a->duration.empty()) opt.stop_after.duration_s = parse_duration_s(a->duration);
      if (a->cycles > 0) opt.stop_after.cycles = a->cycles;
      opt.quiet = a->quiet;
      install_stop_signals();
      opt.stop_flag = stop_flag();
      return with_runtime(a->cfg, tw, [&](core::Runtime& rt) {
        if (const std::string end = rt.missing_end(opt); !end.empty())
          rt.config().root.child_or_empty("cycle").fail("", end);  // refused at once, exit 2
        const auto r = rt.run(opt);
        print_run_result(r);
        if (r.robot_link_ended) return kExitFailure;  // the controller went away: say so to a script
        return r.stop_reason == "interrupted" || r.rows_dropped == 0 ? kExitOk : kExitFailure;
      });
    };
  });
}

}  // namespace mint::app
