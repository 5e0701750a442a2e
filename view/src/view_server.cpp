#include "gs/view/view_server.h"

#include <civetweb.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace gs::view {

namespace {

bool loopback(const char* address) {
  return std::strncmp(address, "127.", 4) == 0 || std::strcmp(address, "::1") == 0;
}

}  // namespace

struct ViewServer::Impl {
  struct Connection {
    Session session;
  };

  ServerSettings settings;
  std::vector<Channel> channels;
  std::string page;
  OnPublish on_publish;
  mg_context* ctx = nullptr;
  int bound_port = 0;
  std::atomic<long> refused{0};
  std::mutex mutex;  // connections and latest
  std::map<mg_connection*, Connection> connections;
  std::map<uint32_t, std::pair<uint64_t, std::string>> latest;  // channel -> (time, message)
  const char* protocols[1] = {kSubprotocol};
  mg_websocket_subprotocols subprotocols{1, protocols};

  bool local_only() const { return loopback(settings.listen.c_str()); }
  // Whether the connection may be served: from loopback, or the server was told to listen wider.
  bool admit(const mg_connection* conn) {
    if (!local_only() || loopback(mg_get_request_info(conn)->remote_addr)) return true;
    ++refused;
    return false;
  }
  static void send(mg_connection* conn, int opcode, const std::string& data) {
    mg_lock_connection(conn);
    mg_websocket_write(conn, opcode, data.data(), data.size());
    mg_unlock_connection(conn);
  }
  // Under mutex: a client's new subscriptions get their channel's latest message.
  void send_latest(mg_connection* conn, const Connection& c) {
    for (const auto& [channel, message] : latest)
      for (uint32_t sub : c.session.subscriptions_to(channel))
        send(conn, MG_WEBSOCKET_OPCODE_BINARY, message_data(sub, message.first, message.second));
  }
  int on_data(mg_connection* conn, int bits, char* data, size_t size);
};

int ViewServer::Impl::on_data(mg_connection* conn, int bits, char* data, size_t size) {
  const int opcode = bits & 0x0f;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  if (opcode != MG_WEBSOCKET_OPCODE_TEXT && opcode != MG_WEBSOCKET_OPCODE_BINARY) return 1;
  const std::string message(data, size);
  std::optional<ClientPublish> published;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = connections.find(conn);
    if (it == connections.end()) return 0;
    try {
      if (opcode == MG_WEBSOCKET_OPCODE_TEXT) {
        it->second.session.on_text(message, channels);
        send_latest(conn, it->second);
      } else {
        published = it->second.session.on_binary(message);
      }
    } catch (const std::exception& e) {  // a bad message is answered, and the connection stays
      send(conn, MG_WEBSOCKET_OPCODE_TEXT, status(2, e.what()));
    }
  }
  if (published) on_publish(*published);
  return 1;
}

ViewServer::ViewServer(ServerSettings settings, std::vector<Channel> channels, std::string page, OnPublish on_publish)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.settings = std::move(settings);
  m.channels = std::move(channels);
  m.page = std::move(page);
  m.on_publish = std::move(on_publish);
  const std::string ports = m.settings.listen + ":" + std::to_string(m.settings.port);
  const char* options[] = {"listening_ports", ports.c_str(), "num_threads", "4", nullptr};
  mg_callbacks callbacks{};
  m.ctx = mg_start(&callbacks, &m, options);
  if (!m.ctx) throw std::runtime_error("--port, --listen: cannot listen on " + ports + " (in use, or not an address of this host)");
  mg_server_port bound[1]{};
  if (mg_get_server_ports(m.ctx, 1, bound) > 0) m.bound_port = bound[0].port;
  mg_set_request_handler(
      m.ctx, "/$",
      [](mg_connection* conn, void* data) -> int {
        auto* self = static_cast<Impl*>(data);
        if (!self->admit(conn)) {
          mg_printf(conn, "HTTP/1.1 403 Forbidden\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
          return 403;
        }
        mg_printf(conn, "HTTP/1.1 200 OK\r\nContent-Type: text/html; charset=utf-8\r\nContent-Length: %zu\r\n"
                        "Cache-Control: no-store\r\nConnection: close\r\n\r\n", self->page.size());
        mg_write(conn, self->page.data(), self->page.size());
        return 200;
      },
      &m);
  mg_set_websocket_handler_with_subprotocols(
      m.ctx, "/ws", &m.subprotocols,
      [](const mg_connection* conn, void* data) -> int { return static_cast<Impl*>(data)->admit(conn) ? 0 : 1; },
      [](mg_connection* conn, void* data) {
        auto* self = static_cast<Impl*>(data);
        std::lock_guard<std::mutex> lock(self->mutex);
        self->connections[conn];
        Impl::send(conn, MG_WEBSOCKET_OPCODE_TEXT,
                   server_info(self->settings.name, std::to_string(reinterpret_cast<uintptr_t>(conn)), self->settings.metadata));
        Impl::send(conn, MG_WEBSOCKET_OPCODE_TEXT, advertise(self->channels));
      },
      [](mg_connection* conn, int bits, char* d, size_t n, void* data) -> int {
        return static_cast<Impl*>(data)->on_data(conn, bits, d, n);
      },
      [](const mg_connection* conn, void* data) {
        auto* self = static_cast<Impl*>(data);
        std::lock_guard<std::mutex> lock(self->mutex);
        self->connections.erase(const_cast<mg_connection*>(conn));
      },
      &m);
}

ViewServer::~ViewServer() { mg_stop(impl_->ctx); }

int ViewServer::port() const { return impl_->bound_port; }
long ViewServer::refused() const { return impl_->refused.load(); }

void ViewServer::publish(uint32_t channel, uint64_t time_ns, const std::string& json) {
  Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.mutex);
  m.latest[channel] = {time_ns, json};
  for (auto& [conn, c] : m.connections)
    for (uint32_t sub : c.session.subscriptions_to(channel))
      Impl::send(conn, MG_WEBSOCKET_OPCODE_BINARY, message_data(sub, time_ns, json));
}

}  // namespace gs::view
