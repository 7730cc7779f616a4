// Monitoring never stops the correction (docs/live.md): a live-view port that is taken, or a live
// view off loopback without its token file, is a warning and a status line, and the run goes on;
// `mint check` (RunConfig::check_only) opens no socket, so it checks an RSI configuration whose
// port another process holds. Loopback only.
#include <mint/core/plugin_host.hpp>
#include <mint/core/runtime.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace mint;
namespace fs = std::filesystem;

namespace {

const std::string kConfigs = std::string(MINT_SOURCE_DIR) + "/configs/";

core::PluginLoader& loader() {
  static core::PluginLoader l({MINT_BUILD_PLUGIN_DIR});
  return l;
}

// A socket of this test on 127.0.0.1, on a port the kernel picks: the port is then taken.
struct Taken {
  int fd = -1;
  int port = 0;
  explicit Taken(int type) {
    fd = ::socket(AF_INET, type | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    if (type == SOCK_STREAM) {
      EXPECT_EQ(::listen(fd, 1), 0);
    }
    socklen_t n = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
  }
  ~Taken() { ::close(fd); }
};

nlohmann::json read_json(const fs::path& file) {
  nlohmann::json j;
  std::ifstream(file) >> j;
  return j;
}

// 30 offline cycles of the prototype with `--live LIVE`: the result, and status.json's monitoring line.
std::pair<core::RunResult, std::string> run_with_live(const std::string& name, const std::string& live) {
  const fs::path dir = fs::path(MINT_BINARY_DIR) / "test-output" / "monitoring" / name;
  fs::remove_all(dir);
  core::Runtime rt(core::load_config(kConfigs + "prototype_sim.yaml"), loader());
  core::RunOptions opt;
  opt.out_dir = dir;
  opt.stop_after.cycles = 30;
  opt.live = live;
  const core::RunResult r = rt.run(opt);
  return {r, read_json(dir / "status.json")["monitoring"].get<std::string>()};
}

}  // namespace

TEST(Monitoring, ABusyLiveViewPortIsAWarningAndTheRunGoesOn) {
  const Taken busy(SOCK_STREAM);
  const auto [r, monitoring] = run_with_live("busy", "127.0.0.1:" + std::to_string(busy.port));
  EXPECT_EQ(r.cycles, 30u);
  EXPECT_EQ(r.stop_reason, "completed");
  EXPECT_FALSE(r.live) << "no live view was opened";
  EXPECT_EQ(monitoring, "live view off: port " + std::to_string(busy.port) + " busy");
}

TEST(Monitoring, OffLoopbackWithoutATokenFileTheLiveViewStaysOffAndTheRunGoesOn) {
  const auto [r, monitoring] = run_with_live("no_token", "0.0.0.0:0");  // --live: no token file given
  EXPECT_EQ(r.cycles, 30u);
  EXPECT_FALSE(r.live);
  EXPECT_EQ(monitoring, "live view off: 0.0.0.0 is not a loopback address and live.token_file is not set");
}

TEST(Monitoring, InTheConfigurationALiveViewOffLoopbackNeedsItsTokenFile) {
  try {
    core::load_config(kConfigs + "prototype_sim.yaml", {{"live", "{host: 0.0.0.0, port: 8080}"}});
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("live.host: 0.0.0.0 is not a loopback address: the live view then asks for "
                                         "a token; give live.token_file"),
              std::string::npos)
        << e.what();
  }
}

// The service holds the RSI port: mint check of its configuration still works (no socket).
TEST(Monitoring, CheckOpensNoSocketSoTheServicesPortIsNoError) {
  const Taken service(SOCK_DGRAM);
  const std::vector<core::Override> port{{"robot.params.listen", "\"127.0.0.1:" + std::to_string(service.port) + "\""}};
  EXPECT_THROW(core::Runtime(core::load_config(kConfigs + "rsi/loopback_sim.yaml", port), loader()), std::exception)
      << "a run cannot listen there";
  core::RunConfig cfg = core::load_config(kConfigs + "rsi/loopback_sim.yaml", port);
  cfg.check_only = true;
  EXPECT_NO_THROW(core::Runtime(std::move(cfg), loader()));
}
