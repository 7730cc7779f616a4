// The dashboard's HTTP server (telemetry.hpp): cpp-httplib, GET of built-in paths only.
#include <mint/core/dashboard_access.hpp>
#include <mint/core/realtime.hpp>
#include <mint/core/telemetry.hpp>

#include "web_assets.hpp"

#include <httplib.h>

#include <charconv>
#include <stdexcept>

#include <pthread.h>

namespace mint::core {

namespace {

constexpr int kStreamWaitMs = 250;       // a stream looks at its stop flag this often
constexpr int kKeepAliveEveryWaits = 8;  // a comment line every ~2 s finds clients that went away

const char* k503 =
    "<!doctype html><html><head><meta charset=\"utf-8\"><title>mint live view: busy</title></head><body>"
    "<h1>503: the live view is full</h1><p>This mint serves at most {} dashboard clients at once, and that many "
    "are connected. Close another dashboard, or raise <code>live.max_clients</code> in the configuration.</p>"
    "</body></html>\n";

std::string busy_page(int max_clients) {
  std::string page = k503;
  page.replace(page.find("{}"), 2, std::to_string(max_clients));
  return page;
}

}  // namespace

struct DashboardServer::Impl {
  DashboardContent content;
  std::string meta_text;
  std::string host;
  int port = 0;
  int max_clients = 4;
  httplib::Server server;
  std::atomic<int> streams{0};
  std::atomic<std::uint64_t> refused{0}, requests{0}, forbidden{0};
  std::atomic<bool> stopping{false}, finished{false};
  std::atomic<int> sched_policy{-1}, sched_priority{-1}, sched_cpus{0};
  std::thread thread;
  bool stopped = false;

  bool take_stream() {
    int n = streams.load();
    while (n < max_clients)
      if (streams.compare_exchange_weak(n, n + 1)) return true;
    return false;
  }

  void refuse(httplib::Response& res) {
    refused.fetch_add(1, std::memory_order_relaxed);
    res.status = 503;
    res.set_header("Retry-After", "5");
    res.set_content(busy_page(max_clients), "text/html; charset=utf-8");
  }

  void stream(httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    const std::uint64_t latest = content.live->latest();
    const auto backlog = static_cast<std::uint64_t>(content.live->capacity());
    auto cursor = std::make_shared<std::uint64_t>(latest > backlog ? latest - backlog : 0);
    auto waits = std::make_shared<int>(0);
    auto first = std::make_shared<bool>(true);
    auto caught_up = std::make_shared<bool>(false);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, cursor, waits, first, caught_up, latest](std::size_t, httplib::DataSink& sink) {
          if (*first) {
            *first = false;
            const std::string hello = "retry: 2000\n\n";
            if (!sink.write(hello.data(), hello.size())) return false;
          }
          if (stopping.load(std::memory_order_acquire)) {
            sink.done();
            return true;
          }
          const FrameStore::Batch b = content.live->next(*cursor, std::chrono::milliseconds(kStreamWaitMs));
          std::string out;
          for (const std::string& f : b.frames) {
            out += "data: ";
            out += f;
            out += "\n\n";
          }
          if (b.frames.empty() && ++*waits >= kKeepAliveEveryWaits) {
            *waits = 0;
            out += ": keep-alive\n\n";
          }
          if (!*caught_up && *cursor >= latest) {
            *caught_up = true;  // the history is sent: what follows is live
            out += "event: live\ndata: {}\n\n";
          }
          if (b.ended) out += "event: end\ndata: {}\n\n";
          if (!out.empty() && !sink.write(out.data(), out.size())) return false;
          if (b.ended) sink.done();
          return true;
        },
        [this](bool) { streams.fetch_sub(1); });
  }

  void routes() {
    for (const WebAsset& a : web_assets()) {
      const std::string path(a.path);
      auto serve = [this, &a](const httplib::Request&, httplib::Response& res) {
        if (a.path == "/index.html" && content.live && streams.load() >= max_clients) return refuse(res);
        res.set_header("Cache-Control", "no-cache");
        res.set_content(reinterpret_cast<const char*>(a.data), a.size, std::string(a.content_type));
      };
      server.Get(path, serve);
      if (path == "/index.html") server.Get("/", serve);
    }
    server.Get("/api/meta", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content(meta_text, "application/json");
    });
    server.Get("/api/frames", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      if (content.live) return res.set_content("[]", "application/json");  // live: /events sends the history
      res.set_content(content.frames_json, "application/json");
    });
    server.Get("/api/log", [this](const httplib::Request& req, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      std::uint64_t after = 0;  // ?after=N: the lines after the N-th; anything else reads as 0
      if (req.has_param("after")) {
        const std::string a = req.get_param_value("after");
        std::from_chars(a.data(), a.data() + a.size(), after);
      }
      res.set_content(content.log ? content.log->json_after(after) : std::string(R"({"next":0,"lines":[]})"),
                      "application/json");
    });
    server.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
      if (!content.live) {
        res.status = 404;
        return res.set_content("a recorded run has no live stream\n", "text/plain");
      }
      if (!take_stream()) return refuse(res);
      stream(res);
    });
    // Before any route: a request for another name (DNS rebinding) or without the token is
    // answered here, and nothing else is.
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      const DashboardAccess access{host, content.host_names, content.token};
      if (!host_allowed(access, req.get_header_value("Host"))) {
        forbidden.fetch_add(1, std::memory_order_relaxed);
        res.status = 403;
        res.set_content(
            "403: this live view answers to " + host + " and live.host_names only (the Host header names another)\n",
            "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      const std::string query_token = req.has_param("token") ? req.get_param_value("token") : "";
      if (!token_matches(access, query_token, req.get_header_value("Cookie"), req.get_header_value("Authorization"))) {
        forbidden.fetch_add(1, std::memory_order_relaxed);
        res.status = 401;
        res.set_content("401: this live view asks for its token: open /?token=... (the text of live.token_file)\n",
                        "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (!content.token.empty() && !query_token.empty())  // the page's own requests then carry it
        res.set_header("Set-Cookie",
                       std::string(kTokenCookie) + "=" + content.token + "; Path=/; HttpOnly; SameSite=Strict");
      return httplib::Server::HandlerResponse::Unhandled;
    });
    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.body.empty())
        res.set_content(std::to_string(res.status) + (res.status == 404 ? ": no such page\n" : "\n"), "text/plain");
    });
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, const std::exception_ptr&) {
      res.status = 500;
      res.set_content("500: internal error\n", "text/plain");
    });
    server.set_logger([this](const httplib::Request&, const httplib::Response&) {
      requests.fetch_add(1, std::memory_order_relaxed);
    });
  }
};

DashboardServer::DashboardServer(const std::string& host, int port, int max_clients, DashboardContent content)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.content = std::move(content);
  m.meta_text = m.content.meta.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  m.host = host;
  m.max_clients = std::max(1, max_clients);
  // Short timeouts: a slow or silent client holds a worker for at most a second a step.
  m.server.set_read_timeout(1, 0);
  m.server.set_write_timeout(1, 0);
  m.server.set_keep_alive_timeout(1);
  m.server.set_keep_alive_max_count(20);
  m.server.set_payload_max_length(4096);
  const std::size_t workers = 2 * static_cast<std::size_t>(m.max_clients) + 6;
  m.server.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  m.routes();
  // cpp-httplib's default adds SO_REUSEPORT: a second mint on the same port would then share the
  // port and answer half the requests. SO_REUSEADDR only: a port in use is refused.
  m.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  const bool bound = port == 0 ? (m.port = m.server.bind_to_any_port(host)) > 0 : m.server.bind_to_port(host, port);
  if (port != 0) m.port = port;
  if (!bound)
    throw std::runtime_error("live view: cannot listen on " + host + ":" + std::to_string(port) +
                             " (address in use, or not an address of this machine)");
  m.thread = std::thread([&m] {
    pthread_setname_np(pthread_self(), "mint-live-http");  // its workers inherit the name
    apply_normal_scheduling();                             // and this
    const ThreadScheduling s = current_thread_scheduling();
    m.sched_policy.store(s.policy);
    m.sched_priority.store(s.priority);
    m.sched_cpus.store(s.cpus);
    m.server.listen_after_bind();
    m.finished.store(true, std::memory_order_release);
  });
}

DashboardServer::~DashboardServer() { stop(); }

void DashboardServer::stop() {
  Impl& m = *impl_;
  if (m.stopped) return;
  m.stopped = true;
  m.stopping.store(true, std::memory_order_release);
  // listen_after_bind may not have started yet (then stop() does nothing): stop until it returned.
  while (!m.finished.load(std::memory_order_acquire)) {
    m.server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (m.thread.joinable()) m.thread.join();
}

int DashboardServer::port() const noexcept { return impl_->port; }
const std::string& DashboardServer::host() const noexcept { return impl_->host; }
int DashboardServer::streams() const noexcept { return impl_->streams.load(); }
std::uint64_t DashboardServer::refused() const noexcept { return impl_->refused.load(); }
std::uint64_t DashboardServer::requests() const noexcept { return impl_->requests.load(); }
std::uint64_t DashboardServer::forbidden() const noexcept { return impl_->forbidden.load(); }
ThreadScheduling DashboardServer::server_thread() const noexcept {
  return {impl_->sched_policy.load(), impl_->sched_priority.load(), impl_->sched_cpus.load()};
}

}  // namespace mint::core
