// Boost.Beast, asynchronous, on the single thread that runs the io_context:
// no locks, since every handler and every broadcast runs there.
#include "http_server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace mvip::ground::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr int kSendBufferBytes = 32 * 1024;  // the kernel doubles it: about 0.3 s of the whole dictionary

std::string decode_url(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(s[i + 1]) && std::isxdigit(s[i + 2])) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

HttpRequest to_request(const http::request<http::string_body>& req) {
  HttpRequest r;
  r.method = std::string(req.method_string());
  const std::string target(req.target());
  const auto q = target.find('?');
  r.target = decode_url(target.substr(0, q));
  if (q != std::string::npos) {
    std::string rest = target.substr(q + 1);
    while (!rest.empty()) {
      const auto amp = rest.find('&');
      const std::string pair = rest.substr(0, amp);
      const auto eq = pair.find('=');
      r.query[decode_url(pair.substr(0, eq))] = eq == std::string::npos ? "" : decode_url(pair.substr(eq + 1));
      rest = amp == std::string::npos ? "" : rest.substr(amp + 1);
    }
  }
  for (const auto& h : req) {
    std::string name(h.name_string());
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers[name] = std::string(h.value());
  }
  r.body = req.body();
  return r;
}

}  // namespace

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, HttpServer& server) : ws_(std::move(socket)), server_(server) {
    // a message is written whole and as soon as it is due: Nagle would hold
    // it for the ACK of the previous one (up to a delayed ACK's 40 ms)
    beast::error_code ec;
    ws_.next_layer().set_option(tcp::no_delay(true), ec);
    // A small kernel send buffer, so that what a slow page has not read waits
    // in its outbox (merged, bounded) and not in the socket: autotuned, it
    // grew to 4 MB, 15 s of the dictionary, that the page read seconds late.
    ws_.next_layer().set_option(net::socket_base::send_buffer_size(kSendBufferBytes), ec);
  }

  void start(http::request<http::string_body> req) {
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->close();
      self->server_.sessions_.insert(self);
      self->read();
    });
  }
  void send_points(const PointBatch& batch) {
    const auto before = outbox_.dropped_points();
    outbox_.add_points(batch);
    server_.dropped_points_ += outbox_.dropped_points() - before;
    if (!writing_) write();
  }
  void send_panel(const std::shared_ptr<const std::string>& message) {
    outbox_.set_panel(message);
    if (!writing_) write();
  }
  void close() { server_.sessions_.erase(shared_from_this()); }

 private:
  // Pages send nothing the server needs; reading detects their going away.
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      self->in_.consume(self->in_.size());
      self->read();
    });
  }
  // One message at a time: what the pump adds meanwhile waits in the outbox
  // and leaves as one message when this write completes.
  void write() {
    if (outbox_.empty()) return;
    writing_ = true;
    const double sent_ms = std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
    out_ = outbox_.take(sent_ms);
    ws_.text(true);
    ws_.async_write(net::buffer(out_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->close();
      self->write();
    });
  }

  websocket::stream<tcp::socket> ws_;
  HttpServer& server_;
  beast::flat_buffer in_;
  PageOutbox outbox_;
  std::string out_;  // the message being written
  bool writing_ = false;
};

namespace {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, HttpServer& server, const HttpServer::Handler& handler)
      : stream_(std::move(socket)), server_(server), handler_(handler) {}

  void read() {
    req_ = {};
    parser_.emplace();
    parser_->body_limit(64 * 1024);  // commands are a few bytes
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;  // closed, or a malformed request: drop the connection
      self->req_ = self->parser_->release();
      self->respond();
    });
  }

 private:
  void respond() {
    if (websocket::is_upgrade(req_)) {
      std::make_shared<WsSession>(stream_.release_socket(), server_)->start(std::move(req_));
      return;
    }
    HttpReply reply;
    try {
      reply = handler_(to_request(req_));
    } catch (const std::exception& e) {
      reply = {500, "text/plain", std::string("internal error: ") + e.what()};
    }
    auto res = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(reply.status), req_.version());
    res->set(http::field::server, "mvip-ground");
    res->set(http::field::content_type, reply.content_type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(req_.keep_alive());
    res->body() = std::move(reply.body);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) return;
      self->read();
    });
  }

  beast::tcp_stream stream_;
  HttpServer& server_;
  const HttpServer::Handler& handler_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::request<http::string_body> req_;
};

}  // namespace

struct HttpServer::Impl {
  Impl(net::io_context& io, HttpServer& server, Handler h) : acceptor(io), owner(server), handler(std::move(h)) {}
  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // the acceptor was closed: the server is stopping
      std::make_shared<HttpSession>(std::move(socket), owner, handler)->read();
      accept();
    });
  }
  tcp::acceptor acceptor;
  HttpServer& owner;
  Handler handler;
};

HttpServer::HttpServer(net::io_context& io, const std::string& address, unsigned short port, Handler handler)
    : impl_(std::make_unique<Impl>(io, *this, std::move(handler))) {
  beast::error_code ec;
  const auto ip = net::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("--address " + address + ": not an IP address");
  const tcp::endpoint endpoint(ip, port);
  auto& a = impl_->acceptor;
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message());
  port_ = a.local_endpoint().port();
  impl_->accept();
}

HttpServer::~HttpServer() {
  beast::error_code ec;
  impl_->acceptor.close(ec);
}

void HttpServer::broadcast_points(const PointBatch& batch) {
  const auto copy = sessions_;  // a failing send may erase its session
  for (const auto& s : copy) s->send_points(batch);
}

void HttpServer::broadcast_panel(const std::string& message) {
  const auto shared = std::make_shared<const std::string>(message);
  const auto copy = sessions_;
  for (const auto& s : copy) s->send_panel(shared);
}

}  // namespace mvip::ground::web
