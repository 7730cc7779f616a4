#pragma once
// What happened on the RSI link, counted in the cycle (plain integers, one writer) and written
// to summary.json by report().
#include <mint/rsi/latency_histogram.hpp>
#include <mint/rsi/reject_reason.hpp>
#include <mint/sdk/plugin.hpp>

#include <cstdint>
#include <string>

namespace mint::kuka_rsi {

struct LinkStatistics {
  std::uint64_t packets = 0;       // datagrams received from the controller's address
  std::uint64_t accepted = 0;      // valid <Rob> packets taken as a cycle's state
  std::uint64_t replies = 0;       // <Sen> replies sent
  std::uint64_t zero_replies = 0;  // of which with a zero correction (inactive, stopped, refused)
  std::uint64_t stop_replies = 0;  // of which with <Stop>1</Stop>
  std::uint64_t rejected = 0;      // malformed packets (see by_reason)
  rsi::RejectCounts by_reason{};
  std::uint64_t missing_pose = 0;     // valid packets without RIst or RSol (check the SEND list)
  std::uint64_t foreign = 0;          // datagrams from senders that may not be the controller, dropped
  std::uint64_t refused_senders = 0;  // from an allowed sender, too soon for a new session: dropped
  std::uint64_t contested = 0;        // from the session's host on another port while it was live
  std::uint64_t duplicates = 0;       // same IPOC again, dropped (never answered twice)
  std::uint64_t stale = 0;            // older IPOC than one already taken (reordered), dropped
  std::uint64_t superseded = 0;       // taken but a newer packet was already queued: not answered
  std::uint64_t unanswered = 0;       // taken but send() was not called before the next receive()
  std::uint64_t ipoc_gaps = 0;        // packets missing from the IPOC sequence (lost on the way)
  std::uint64_t ipoc_restarts = 0;    // IPOC jumped far back: a new RSI session
  std::uint64_t timeouts = 0;         // receive() calls that saw no packet in time
  std::uint64_t socket_errors = 0;
  std::uint64_t scaled = 0;   // corrections scaled down to the per-cycle limits
  std::uint64_t refused = 0;  // corrections refused (NaN, not a rotation): zero sent
  std::uint64_t send_without_packet = 0;
  std::int64_t controller_late = 0;     // the controller's <Delay D>, last seen
  std::uint64_t ipoc_step = 0;          // smallest IPOC step seen (12 or 4 on RSI 3, 1 on RSI 2)
  std::uint64_t last_ipoc = 0;          // newest IPOC taken
  rsi::LatencyHistogram reply_latency;  // receive -> send, ns

  void write(sdk::ReportSink& sink) const {
    const auto n = [&](const char* key, double v) { sink.number(key, v); };
    n("packets", static_cast<double>(packets));
    n("accepted", static_cast<double>(accepted));
    n("replies", static_cast<double>(replies));
    n("zero_replies", static_cast<double>(zero_replies));
    n("stop_replies", static_cast<double>(stop_replies));
    n("late_replies", static_cast<double>(controller_late));
    n("rejected", static_cast<double>(rejected));
    for (std::size_t i = 1; i < rsi::kRejectReasonCount; ++i)
      if (by_reason[i] != 0)
        sink.number("rejected." + std::string(to_string(static_cast<rsi::RejectReason>(i))),
                    static_cast<double>(by_reason[i]));
    n("missing_pose", static_cast<double>(missing_pose));
    n("foreign_dropped", static_cast<double>(foreign));
    n("refused_dropped", static_cast<double>(refused_senders));
    n("contested_dropped", static_cast<double>(contested));
    n("duplicates", static_cast<double>(duplicates));
    n("stale", static_cast<double>(stale));
    n("superseded", static_cast<double>(superseded));
    n("unanswered", static_cast<double>(unanswered));
    n("ipoc_gaps", static_cast<double>(ipoc_gaps));
    n("ipoc_restarts", static_cast<double>(ipoc_restarts));
    n("ipoc_step", static_cast<double>(ipoc_step));
    n("last_ipoc", static_cast<double>(last_ipoc));
    n("timeouts", static_cast<double>(timeouts));
    n("socket_errors", static_cast<double>(socket_errors));
    n("scaled_corrections", static_cast<double>(scaled));
    n("refused_corrections", static_cast<double>(refused));
    n("send_without_packet", static_cast<double>(send_without_packet));
    n("reply_latency_p50_us", reply_latency.quantile_ns(0.50) / 1e3);
    n("reply_latency_p99_us", reply_latency.quantile_ns(0.99) / 1e3);
    n("reply_latency_p999_us", reply_latency.quantile_ns(0.999) / 1e3);
    n("reply_latency_max_us", static_cast<double>(reply_latency.max_ns()) / 1e3);
  }
};

}  // namespace mint::kuka_rsi
