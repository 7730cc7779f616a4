// The robot link end to end: mint's Runtime with kuka_rsi (clock: robot, no modules) against a
// controller-side test peer written here with plain POSIX sockets (not mint-rsi-sim). The peer
// plays a KRL program that runs, is stopped for 5 s, is started again (RSI restarts: IPOC from a
// new base, a new source port), and is stopped for good; a second sender tries to drive the robot
// during the second session. The log must name each transition once, summary.json must count 2
// sessions and 2 silences, and the end policy (end_after_silence_ms) must end the run with its
// reason. Loopback only; every loop is bounded.
#include "rsi_test_support.hpp"

#include <mint/core/plugin_host.hpp>
#include <mint/core/runtime.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

using namespace mint;
namespace fs = std::filesystem;

// The controller's side: one UDP socket (its own source port), <Rob> packets every period.
class TestController {
 public:
  // `host`: the loopback address it sends from (127.0.0.2 plays another host of the cell).
  explicit TestController(std::uint16_t mint_port, const char* host = "127.0.0.1") {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    ::inet_pton(AF_INET, host, &local.sin_addr);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
    socklen_t n = sizeof local;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &n);
    port_ = ntohs(local.sin_port);
    to_.sin_family = AF_INET;
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to_.sin_port = htons(mint_port);
    timeval tv{0, 2000};  // replies are read without waiting for them
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~TestController() { ::close(fd_); }
  TestController(const TestController&) = delete;
  TestController& operator=(const TestController&) = delete;

  std::uint16_t port() const { return port_; }
  void send_text(const std::string& text) {
    ::sendto(fd_, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }
  void send_rob(std::uint64_t ipoc) {
    char packet[512];
    std::snprintf(packet, sizeof packet,
                  "<Rob Type=\"KUKA\"><RIst X=\"1200.0\" Y=\"0.0\" Z=\"700.0\" A=\"0.0\" B=\"0.0\" C=\"0.0\"/>"
                  "<RSol X=\"1200.0\" Y=\"0.0\" Z=\"700.0\" A=\"0.0\" B=\"0.0\" C=\"0.0\"/><Delay D=\"0\"/>"
                  "<IPOC>%llu</IPOC></Rob>",
                  static_cast<unsigned long long>(ipoc));
    send_text(packet);
  }
  // Replies that arrived so far (and whether one of them carried Stop).
  int drain_replies() {
    char buffer[1024];
    int n = 0;
    for (int i = 0; i < 1000; ++i) {
      const auto got = ::recv(fd_, buffer, sizeof buffer, 0);
      if (got <= 0) break;
      if (std::string(buffer, static_cast<std::size_t>(got)).find("<Stop>1</Stop>") != std::string::npos)
        saw_stop_ = true;
      ++n;
    }
    return n;
  }
  bool saw_stop() const { return saw_stop_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  sockaddr_in to_{};
  bool saw_stop_ = false;
};

constexpr int kPeriodMs = 12;
constexpr int kPackets = 40;  // per session
constexpr std::uint64_t kFirstBase = 1'000'000, kSecondBase = 12;

// One session: `packets` packets at the period from `c`, IPOC from `base` in steps of the period;
// returns the last IPOC sent. `intruder`, when given, sends 5 packets of its own mid-session.
std::uint64_t play_session(TestController& c, std::uint64_t base, TestController* intruder, int& replies,
                           int packets = kPackets) {
  auto next = std::chrono::steady_clock::now();
  std::uint64_t ipoc = base;
  for (int i = 0; i < packets; ++i) {
    ipoc = base + static_cast<std::uint64_t>(i) * kPeriodMs;
    c.send_rob(ipoc);
    if (intruder && i >= 10 && i < 15) intruder->send_rob(ipoc + 1);
    next += std::chrono::milliseconds(kPeriodMs);
    std::this_thread::sleep_until(next);
    replies += c.drain_replies();
  }
  return ipoc;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The RSI link alone (configs/rsi/loopback_sim.yaml) on a free port, the runtime on a thread of
// its own with its log captured; its files in test-output/rsi/<name>/ (status.json there, the
// run in run/).
class LinkRun {
 public:
  LinkRun(const std::string& name, std::vector<core::Override> overrides)
      : dir_(fs::path(MINT_BINARY_DIR) / "test-output" / "rsi" / name),
        loader_({MINT_BUILD_PLUGIN_DIR}),
        rt_(core::load_config(std::string(MINT_SOURCE_DIR) + "/configs/rsi/loopback_sim.yaml", with_port(overrides)),
            loader_),
        port_(rsi::testing::listening_on(rt_.robot()).port()) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    log_ = core::default_logger();
    log_->sinks().push_back(sink_);
    log_->set_level(spdlog::level::info);
    thread_ = std::thread([this] {
      core::RunOptions opt;
      opt.out_dir = dir_ / "run";
      opt.status_file = dir_ / "status.json";
      result_ = rt_.run(opt);
    });
  }
  ~LinkRun() {
    if (thread_.joinable()) finish();
  }
  std::uint16_t port() const { return port_; }
  const fs::path& dir() const { return dir_; }
  // Waits for the run's end (its policy ends it); the log's text.
  std::string finish() {
    thread_.join();
    log_->flush();
    log_->sinks().pop_back();
    return text_.str();
  }
  const core::RunResult& result() const { return result_; }

 private:
  static std::vector<core::Override> with_port(std::vector<core::Override> o) {
    o.push_back({"robot.params.listen", "\"127.0.0.1:0\""});
    o.push_back({"robot.params.late_limit", "1000000"});
    return o;
  }
  fs::path dir_;
  core::PluginLoader loader_;
  core::Runtime rt_;
  std::uint16_t port_ = 0;
  std::ostringstream text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_ = std::make_shared<spdlog::sinks::ostream_sink_mt>(text_);
  std::shared_ptr<spdlog::logger> log_;
  core::RunResult result_;
  std::thread thread_;
};

TEST(RobotLink, AControllerThatStopsRestartsAndEndsIsFollowedAndSaidPlainly) {
  // A silence of 1 s is logged (the default 100 ms would see a loaded test machine's scheduling
  // gaps as silences), one of 7 s ends the run (the 5 s pause of the program does not, with room
  // for a loaded machine).
  LinkRun mint("link_sessions",
               {{"robot.params.silent_after_ms", "1000"}, {"robot.params.end_after_silence_ms", "7000"}});
  const std::uint16_t port = mint.port();
  ASSERT_NE(port, 0);

  int replies = 0;
  std::uint16_t first_port = 0, second_port = 0;
  std::uint64_t last_first = 0, last_second = 0;
  {
    TestController program(port);
    first_port = program.port();
    program.send_text("<Sen>not a Rob packet</Sen>");  // one malformed packet: its reason by name
    last_first = play_session(program, kFirstBase, nullptr, replies);
  }
  std::this_thread::sleep_for(std::chrono::seconds(5));  // the KRL program stopped, edited
  {
    TestController restarted(port);                   // RSI_ON again: a new socket, IPOC from its start value
    TestController second_sender(port, "127.0.0.2");  // another host of the cell network
    second_port = restarted.port();
    ASSERT_NE(first_port, second_port);
    last_second = play_session(restarted, kSecondBase, &second_sender, replies);
    EXPECT_EQ(second_sender.drain_replies(), 0) << "a second sender is never answered";
  }
  const std::string text = mint.finish();  // ended by the policy, 7 s after the last packet
  const core::RunResult& result = mint.result();

  const std::string first_peer = "127.0.0.1:" + std::to_string(first_port);
  const std::string second_peer = "127.0.0.1:" + std::to_string(second_port);
  const std::string reason =
      "controller silent for 7 s (last IPOC " + std::to_string(last_second) + ", " + second_peer + ")";
  EXPECT_EQ(result.stop_reason, reason);
  EXPECT_TRUE(result.robot_link_ended);

  // Each transition once, with the peer and the IPOC.
  EXPECT_EQ(count(text, "link connected: session 1 from " + first_peer + ", first IPOC " + std::to_string(kFirstBase)),
            1)
      << text;
  EXPECT_EQ(count(text, "link silent: no packet from " + first_peer + " for 1000 ms after IPOC " +
                            std::to_string(last_first)),
            1)
      << text;
  EXPECT_EQ(count(text, "link connected: session 2 from " + second_peer + ", IPOC " + std::to_string(kSecondBase) +
                            " (the controller restarted: a new session)"),
            1)
      << text;
  EXPECT_EQ(count(text, "link silent: no packet from " + second_peer + " for 1000 ms after IPOC " +
                            std::to_string(last_second)),
            1)
      << text;
  EXPECT_EQ(count(text, "link ended: " + reason), 1) << text;
  EXPECT_EQ(count(text, "link "), 5) << "no other link lines: " << text;
  EXPECT_EQ(count(text, "first malformed RSI packet of its kind (wrong_root)"), 1) << text;
  // The other host's 5 packets within 60 ms: logged at once, then (a line a second at most) the
  // count once the second is over.
  EXPECT_EQ(count(text, "robot: sender 127.0.0.2:"), 2) << text;
  EXPECT_EQ(count(text, " dropped: not the controller (1 foreign so far)"), 1) << text;
  EXPECT_EQ(count(text, " dropped: not the controller (5 foreign so far)"), 1) << text;
  EXPECT_EQ(count(text, "watchdog"), 0) << "the wait for a packet is no stage the watchdog times: " << text;

  nlohmann::json summary;
  std::ifstream(mint.dir() / "run" / "summary.json") >> summary;
  const auto& robot = summary["plugins"]["robot"];
  EXPECT_EQ(robot["link_sessions"].get<double>(), 2.0);
  EXPECT_EQ(robot["link_silences"].get<double>(), 2.0);
  EXPECT_EQ(robot["link_state"].get<std::string>(), "ended");
  EXPECT_EQ(robot["foreign_dropped"].get<double>(), 5.0);
  EXPECT_EQ(robot["rejected.wrong_root"].get<double>(), 1.0);
  EXPECT_EQ(summary["stop_reason"].get<std::string>(), reason);
  EXPECT_FALSE(summary["watchdog_tripped"].get<bool>());
  // The jitter is packet to packet within a stream: the 5 s pause is a silence, not jitter (it
  // was its 5 s maximum); the packets that are jitter are every one but the first of each stream.
  EXPECT_LT(summary["jitter_us"]["max_us"].get<double>(), 1e6) << summary["jitter_us"].dump();
  EXPECT_LE(summary["jitter_us"]["count"].get<double>(), 2.0 * kPackets - 2);
  EXPECT_GT(summary["robot_timeouts"].get<double>(), 0.0);

  // Every accepted packet is a tick, answered and recorded; the silences are no ticks.
  const double accepted = robot["accepted"].get<double>();
  const double superseded = robot["superseded"].get<double>();
  EXPECT_EQ(accepted, 2.0 * kPackets);
  EXPECT_EQ(static_cast<double>(result.cycles), accepted - superseded);
  EXPECT_EQ(result.rows_written, result.cycles);
  EXPECT_EQ(robot["replies"].get<double>(), static_cast<double>(result.cycles)) << "each tick answered once";
  EXPECT_GT(replies, 0) << "the controller got its answers";
  EXPECT_LE(replies, static_cast<int>(result.cycles));
}

// Takeover, end to end: an impostor on another port of the controller's host, during a silence
// (refused, logged once at once, counted) and during the live session (a contested link: Stop to
// the session, the run ends naming both senders); status.json and summary.json say so.
TEST(RobotLink, AnImpostorIsRefusedInASilenceAndContestsTheLiveSessionWhichStops) {
  // A silence after 300 ms (a loaded machine's gaps are shorter), a new port only after 2 s; the
  // end policy bounds the test if the contest were missed.
  LinkRun mint("link_takeover", {{"robot.params.silent_after_ms", "300"},
                                 {"robot.params.new_session_after_ms", "2000"},
                                 {"robot.params.end_after_silence_ms", "5000"}});
  TestController program(mint.port()), impostor(mint.port());
  int replies = 0;
  const std::uint64_t last = play_session(program, kFirstBase, nullptr, replies);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // silent, not yet 2 s
  int impostor_replies = 0;
  play_session(impostor, 5, nullptr, impostor_replies, 10);         // a would-be new session: refused
  play_session(program, last + kPeriodMs, &impostor, replies, 20);  // resumes; the impostor contests
  const std::string text = mint.finish();
  const core::RunResult& result = mint.result();
  impostor_replies += impostor.drain_replies();
  program.drain_replies();

  const std::string session = "127.0.0.1:" + std::to_string(program.port());
  const std::string other = "127.0.0.1:" + std::to_string(impostor.port());
  EXPECT_EQ(impostor_replies, 0) << "an impostor is never answered";
  EXPECT_TRUE(program.saw_stop()) << "the session was told Stop";
  EXPECT_EQ(result.stop_reason, "link contested: packets from " + session + " (the session) and " + other +
                                    ", both of the controller's host");
  EXPECT_EQ(count(text, "robot: sender " + other + " (the session: " + session +
                            ") refused: the session's sender has been quiet for less than new_session_after_ms (1 "
                            "refused so far)"),
            1)
      << text;
  EXPECT_EQ(count(text, "(10 refused so far)"), 1) << "10 packets in 120 ms: one line, the count at the end: " << text;
  EXPECT_EQ(count(text, " refused: "), 2) << text;
  EXPECT_EQ(count(text, "robot: link contested: packets from " + session + " (the session) and " + other +
                            " in one session, both of the controller's host: zero correction and Stop sent"),
            1)
      << text;
  EXPECT_EQ(count(text, "link connected again: session 1 from " + session), 1) << text;

  nlohmann::json summary;
  std::ifstream(mint.dir() / "run" / "summary.json") >> summary;
  const auto& robot = summary["plugins"]["robot"];
  EXPECT_EQ(robot["refused_dropped"].get<double>(), 10.0);
  EXPECT_GE(robot["contested_dropped"].get<double>(), 1.0);
  EXPECT_EQ(robot["link_sessions"].get<double>(), 1.0);
  EXPECT_EQ(robot["stop_reason"].get<std::string>(), "contested");
  EXPECT_EQ(summary["stop_reason"].get<std::string>(), result.stop_reason);

  nlohmann::json status;
  std::ifstream(mint.dir() / "status.json") >> status;
  EXPECT_NE(status["link"].get<std::string>().find("robot: link contested: packets from " + session), std::string::npos)
      << status.dump();
  EXPECT_NE(status["senders"].get<std::string>().find("(10 refused so far)"), std::string::npos) << status.dump();
  EXPECT_EQ(status["last_problem"].get<std::string>().find("robot: robot:"), std::string::npos) << status.dump();
}

}  // namespace
