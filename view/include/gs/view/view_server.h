#pragma once
// gs-view's web side on civetweb: on one port, the page over HTTP (GET /) and the
// Foxglove WebSocket protocol (any other path's upgrade, subprotocol
// foxglove.websocket.v1), which the page itself speaks. Local only unless told: it
// listens on 127.0.0.1 and refuses a request from anywhere but loopback.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gs/view/foxglove.h"

namespace gs::view {

struct ServerSettings {
  std::string listen = "127.0.0.1";  // the address to bind; anything but loopback lets other hosts in
  int port = 8765;                    // 0: a free one (port() says which)
  std::string name = "gs-view";
  std::map<std::string, std::string> metadata;  // serverInfo's (the world's shape, for the page)
};

class ViewServer {
 public:
  using OnPublish = std::function<void(const ClientPublish&)>;
  // Throws std::runtime_error when the port cannot be bound, naming it.
  ViewServer(ServerSettings settings, std::vector<Channel> channels, std::string page, OnPublish on_publish);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const;
  // A message on a channel, to every client subscribed to it; kept as the channel's
  // latest, which a client gets when it subscribes.
  void publish(uint32_t channel, uint64_t time_ns, const std::string& json);
  long refused() const;  // requests refused for coming from another host

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs::view
