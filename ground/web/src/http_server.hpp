// The web console's transport: HTTP/1.1 and WebSocket on Boost.Beast, one
// thread (the io_context's). Requests go to one handler; WebSocket pages on
// /ws receive the live points and the panel, each page through its own
// PageOutbox (page_outbox.hpp: what waits while a write is under way goes
// out as one message, at most 1 s of points waits, the panel newest-wins).
#pragma once

#include <boost/asio/io_context.hpp>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "page_outbox.hpp"

namespace mvip::ground::web {

struct HttpRequest {
  std::string method;  // "GET", "POST"
  std::string target;  // path without the query
  std::map<std::string, std::string> query;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
};

struct HttpReply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

class WsSession;

class HttpServer {
 public:
  using Handler = std::function<HttpReply(const HttpRequest&)>;

  // Listens on address:port (port 0: any free port); throws
  // std::runtime_error naming the address when it cannot.
  HttpServer(boost::asio::io_context& io, const std::string& address, unsigned short port, Handler handler);
  ~HttpServer();
  unsigned short port() const { return port_; }
  // To every open WebSocket page. Call on the io_context's thread.
  void broadcast_points(const PointBatch& batch);
  void broadcast_panel(const std::string& message);
  std::size_t pages() const { return sessions_.size(); }
  std::uint64_t dropped_points() const { return dropped_points_; }

 private:
  struct Impl;
  friend class WsSession;
  std::unique_ptr<Impl> impl_;
  unsigned short port_ = 0;
  std::set<std::shared_ptr<WsSession>> sessions_;
  std::uint64_t dropped_points_ = 0;
};

}  // namespace mvip::ground::web
