// The web console's transport: HTTP/1.1 and WebSocket on Boost.Beast, one
// thread (the io_context's). Requests go to one handler; WebSocket pages on
// /ws receive what broadcast() sends. A page that falls behind (more than
// kMaxQueued messages waiting) loses the oldest, counted, rather than
// growing the server's memory.
#pragma once

#include <boost/asio/io_context.hpp>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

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
  static constexpr std::size_t kMaxQueued = 256;
  using Handler = std::function<HttpReply(const HttpRequest&)>;

  // Listens on address:port (port 0: any free port); throws
  // std::runtime_error naming the address when it cannot.
  HttpServer(boost::asio::io_context& io, const std::string& address, unsigned short port, Handler handler);
  ~HttpServer();
  unsigned short port() const { return port_; }
  // To every open WebSocket page. Call on the io_context's thread.
  void broadcast(const std::string& text);
  std::size_t pages() const { return sessions_.size(); }
  std::uint64_t dropped() const { return dropped_; }
  std::size_t deepest_queue() const { return deepest_queue_; }

 private:
  struct Impl;
  friend class WsSession;
  std::unique_ptr<Impl> impl_;
  unsigned short port_ = 0;
  std::set<std::shared_ptr<WsSession>> sessions_;
  std::uint64_t dropped_ = 0;
  std::size_t deepest_queue_ = 0;
};

}  // namespace mvip::ground::web
