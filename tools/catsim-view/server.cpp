// The HTTP + Foxglove WebSocket server (Boost.Beast): static files of the page on
// GET, foxglove.websocket.v1 on an upgrade of any path. One io thread owns every
// client and the Hub's state; sources reach it through net::post.
#include "view.hpp"

#include <catsim/error.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <array>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace catsim::view {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";

std::string assetPath(const std::string& target_in) {
  std::string target = target_in.substr(0, target_in.find_first_of("?#"));
  if (target.empty() || target[0] != '/') return "";
  std::string decoded;
  for (size_t i = 0; i < target.size(); ++i) {
    char c = target[i];
    if (c == '%') {
      if (i + 2 >= target.size() || !std::isxdigit(static_cast<unsigned char>(target[i + 1])) ||
          !std::isxdigit(static_cast<unsigned char>(target[i + 2])))
        return "";
      c = static_cast<char>(std::stoi(target.substr(i + 1, 2), nullptr, 16));
      if (c == '/') return "";  // an encoded separator is never a plain path
      i += 2;
    }
    if (c == '\0' || c == '\\') return "";
    decoded += c;
  }
  std::string rel;
  size_t start = 1;
  while (start <= decoded.size()) {
    size_t end = decoded.find('/', start);
    if (end == std::string::npos) end = decoded.size();
    std::string seg = decoded.substr(start, end - start);
    if (!seg.empty()) {
      if (seg[0] == '.') return "";  // "..", ".", hidden files
      if (!rel.empty()) rel += '/';
      rel += seg;
    } else if (end != decoded.size()) {
      return "";  // "//"
    }
    start = end + 1;
  }
  if (rel.empty() || decoded.back() == '/') rel += rel.empty() ? "index.html" : "/index.html";
  return rel;
}

namespace {

const char* mimeType(const std::string& path) {
  auto ext = fs::path(path).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

void putLe(std::string& s, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
/// message data's head: opcode 1, the subscription, the time (ns); the ROS 1 bytes follow
std::string dataHead(uint32_t sub, int64_t t_ns) {
  std::string head(1, '\x01');
  putLe(head, sub, 4);
  putLe(head, static_cast<uint64_t>(t_ns), 8);
  return head;
}
/// a time message: opcode 2, the time (ns)
std::string timeFrame(int64_t t_ns) {
  std::string head(1, '\x02');
  putLe(head, static_cast<uint64_t>(t_ns), 8);
  return head;
}
uint32_t getLe32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<uint8_t>(p[i])) << (8 * i);
  return v;
}

struct Out {
  bool binary;
  std::string head;                         // op + ids (or a whole JSON text)
  std::shared_ptr<const std::string> body;  // shared payload, may be null
  uint32_t sub{UINT32_MAX};                 // the subscription of message data
  [[nodiscard]] size_t size() const { return head.size() + (body ? body->size() : 0); }
};

}  // namespace

class Client;

struct Server::Impl final : Sink {
  ServerOptions opt;
  Source& src;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  fs::path root;
  // io-thread state
  std::map<uint32_t, Channel> chans;
  std::map<uint32_t, std::pair<int64_t, std::shared_ptr<const std::string>>> latest;
  std::set<std::shared_ptr<Client>> clients;
  unsigned pending_upgrades{0};
  int64_t last_time{-1};  // the last time sent: a new client gets it at once (a paused bag sends none)

  Impl(ServerOptions o, Source& s) : opt(std::move(o)), src(s) {}

  void accept();
  void onUpgrade(tcp::socket sock, http::request<http::string_body> req);
  void wantedChanged();
  void subscribed(Client& c, uint32_t sub, uint32_t channel);
  json advertiseJson(const std::vector<Channel>& list) const;

  // Sink: any thread
  void channels(std::vector<Channel> all) override;
  void message(uint32_t channel, int64_t t, std::shared_ptr<const std::string> bytes) override;
  void time(int64_t t) override;
  void status(int level, const std::string& text) override;
  void resetLatest() override {
    net::post(ioc, [this] { latest.clear(); });
  }
};

/// one WebSocket client: its subscriptions, its channels, its write queue
class Client : public std::enable_shared_from_this<Client> {
 public:
  Client(Server::Impl& s, tcp::socket sock) : srv_(s), ws_(std::move(sock)) {}

  void start(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
      res.set(http::field::server, "catsim-view");
      res.set(http::field::sec_websocket_protocol, kSubprotocol);
    }));
    ws_.read_message_max(srv_.opt.max_frame);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) { self->onAccept(ec); });
  }

  /// queues a frame. A subscription keeps at most a few messages waiting (2 above 64 KiB,
  /// 32 below): a client slower than a channel gets its newest messages late rather than
  /// every message ever later, and one heavy channel (a point cloud) never holds back the rest
  void send(Out o) {
    if (closed_) return;
    if (queued_ + o.size() > srv_.opt.max_queue && !queue_.empty()) {
      ++dropped_;  // times and statuses too: a client that reads nothing holds 16 MiB at most
      return;
    }
    if (o.sub != UINT32_MAX) {
      size_t limit = o.size() > 64 * 1024 ? 2 : 32;
      auto& n = pending_[o.sub];
      if (n >= limit) {
        ++dropped_;
        // said to the client (Foxglove shows it among its problems), at most every 5 s
        auto now = std::chrono::steady_clock::now();
        if (now - said_dropped_ > std::chrono::seconds(5)) {
          said_dropped_ = now;
          status(1, std::to_string(dropped_) +
                        " messages dropped so far: this client reads slower than they come "
                        "(each subscription keeps its newest)");
        }
        return;
      }
      ++n;
    }
    queued_ += o.size();
    queue_.push_back(std::move(o));
    if (queue_.size() == 1) write();
  }
  void sendJson(const json& j) { send(Out{false, j.dump(-1, ' ', false, json::error_handler_t::replace), nullptr}); }
  void status(int level, const std::string& text) { sendJson({{"op", "status"}, {"level", level}, {"message", text}}); }

  void close() {
    if (closed_) return;
    closed_ = true;
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
  }

  /// sub id -> channel
  std::map<uint32_t, uint32_t> subs;
  /// client channel id -> (topic, type)
  std::map<uint32_t, std::pair<std::string, std::string>> advertised;

 private:
  void onAccept(beast::error_code ec) {
    --srv_.pending_upgrades;
    if (ec) return;
    srv_.clients.insert(shared_from_this());
    json info = {{"op", "serverInfo"},
                 {"name", "catsim-view"},
                 {"capabilities", {"clientPublish", "time", "parameters"}},
                 {"supportedEncodings", {"ros1"}},
                 {"metadata", srv_.src.metadata()},
                 {"sessionId", std::to_string(::getpid())}};
    for (auto& [k, v] : info["metadata"].items())
      if (!v.is_string()) v = v.dump();  // the protocol's metadata is a map of strings
    sendJson(info);
    std::vector<Channel> list;
    for (auto& [id, c] : srv_.chans) list.push_back(c);
    sendJson(srv_.advertiseJson(list));
    if (srv_.last_time >= 0) send(Out{true, timeFrame(srv_.last_time), nullptr});
    read();
  }

  void read() {
    ws_.async_read(buf_, [self = shared_from_this()](beast::error_code ec, size_t) { self->onRead(ec); });
  }

  void onRead(beast::error_code ec) {
    if (ec) return gone();
    std::string data = beast::buffers_to_string(buf_.data());
    buf_.consume(buf_.size());
    if (ws_.got_text())
      onText(data);
    else
      onBinary(data);
    if (!closed_) read();
  }

  void onText(const std::string& text) {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("op") || !j["op"].is_string())
      return status(2, "not a JSON object with an \"op\" string");
    try {
      std::string op = j["op"];
      if (op == "subscribe") {
        for (auto& s : j.at("subscriptions")) {
          uint32_t id = s.at("id").get<uint32_t>(), ch = s.at("channelId").get<uint32_t>();
          if (!srv_.chans.count(ch)) {
            status(2, "subscribe: no channel " + std::to_string(ch));
            continue;
          }
          if (subs.count(id)) {
            status(2, "subscribe: subscription id " + std::to_string(id) + " is in use");
            continue;
          }
          subs[id] = ch;
          srv_.subscribed(*this, id, ch);
        }
        srv_.wantedChanged();
      } else if (op == "unsubscribe") {
        for (auto& id : j.at("subscriptionIds")) subs.erase(id.get<uint32_t>());
        srv_.wantedChanged();
      } else if (op == "advertise") {
        for (auto& c : j.at("channels")) {
          uint32_t id = c.at("id").get<uint32_t>();
          std::string enc = c.at("encoding"), topic = c.at("topic"), type = c.at("schemaName");
          if (enc != "ros1") {
            status(2, "advertise " + topic + ": encoding " + enc + " is not supported (ros1 is)");
            continue;
          }
          advertised[id] = {topic, type};
        }
      } else if (op == "unadvertise") {
        for (auto& id : j.at("channelIds")) advertised.erase(id.get<uint32_t>());
      } else if (op == "getParameters") {
        std::vector<std::string> names = j.value("parameterNames", std::vector<std::string>{});
        json r = {{"op", "parameterValues"}, {"parameters", srv_.src.getParameters(names)}};
        if (j.contains("id")) r["id"] = j["id"];
        sendJson(r);
      } else if (op == "setParameters") {
        std::string err = srv_.src.setParameters(j.at("parameters"));
        if (!err.empty()) status(2, "setParameters: " + err);
        if (j.contains("id")) {
          std::vector<std::string> names;
          for (auto& p : j.at("parameters")) names.push_back(p.at("name").get<std::string>());
          sendJson({{"op", "parameterValues"}, {"parameters", srv_.src.getParameters(names)}, {"id", j["id"]}});
        }
      } else {
        status(2, "op " + op + " is not supported");
      }
    } catch (const json::exception& e) {
      status(2, std::string("malformed ") + j["op"].get<std::string>() + ": " + e.what());
    }
  }

  void onBinary(const std::string& data) {
    if (data.size() < 5 || data[0] != 1) return status(2, "binary message: only client message data (op 1) is taken");
    uint32_t id = getLe32(data.data() + 1);
    auto it = advertised.find(id);
    if (it == advertised.end())
      return status(2, "message data on channel " + std::to_string(id) + ", never advertised");
    std::weak_ptr<Client> me = shared_from_this();
    auto& ioc = srv_.ioc;
    srv_.src.publish(
        ClientPublish{it->second.first, it->second.second, data.substr(5), [me, &ioc](const std::string& why) {
                        net::post(ioc, [me, why] {
                          if (auto c = me.lock()) c->status(2, why);
                        });
                      }});
  }

  void write() {
    auto& o = queue_.front();
    ws_.binary(o.binary);
    std::array<net::const_buffer, 2> bufs{net::buffer(o.head), o.body ? net::buffer(*o.body) : net::const_buffer()};
    ws_.async_write(bufs, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) return self->gone();
      auto& done = self->queue_.front();
      self->queued_ -= done.size();
      if (done.sub != UINT32_MAX) --self->pending_[done.sub];
      self->queue_.pop_front();
      if (!self->queue_.empty()) self->write();
    });
  }

  void gone() {
    closed_ = true;  // a write in flight still owns queue_.front(): the queue goes with the client
    auto self = shared_from_this();
    if (srv_.clients.erase(self)) srv_.wantedChanged();
  }

  Server::Impl& srv_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buf_;
  std::deque<Out> queue_;
  size_t queued_{0};
  std::map<uint32_t, size_t> pending_;  ///< subscription -> its messages in queue_
  uint64_t dropped_{0};
  std::chrono::steady_clock::time_point said_dropped_{};
  bool closed_{false};
};

/// one HTTP connection: static files, or the upgrade to a Client
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Server::Impl& s, tcp::socket sock) : srv_(s), stream_(std::move(sock)) {}
  void read() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(4 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buf_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, size_t) { self->onRead(ec); });
  }

 private:
  void onRead(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return shut();
    if (ec) return respond(http::status::bad_request, "catsim-view: bad request: " + ec.message() + "\n", false);
    auto req = parser_->release();
    if (websocket::is_upgrade(req)) {
      bool proto = false;
      std::string offered(req[http::field::sec_websocket_protocol]);
      std::stringstream ss(offered);
      for (std::string p; std::getline(ss, p, ',');) {
        p.erase(0, p.find_first_not_of(' '));
        p.erase(p.find_last_not_of(' ') + 1);
        if (p == kSubprotocol) proto = true;
      }
      if (!proto)
        return respond(http::status::bad_request,
                       std::string("catsim-view: WebSocket clients must offer the subprotocol ") + kSubprotocol + "\n",
                       false);
      if (srv_.clients.size() + srv_.pending_upgrades >= srv_.opt.max_clients)
        return respond(http::status::service_unavailable,
                       "catsim-view: " + std::to_string(srv_.opt.max_clients) +
                           " clients are connected, the most it takes (--max-clients)\n",
                       false);
      ++srv_.pending_upgrades;
      stream_.expires_never();
      // a small send buffer: what a slow client has not read yet waits in our queue, where a
      // subscription keeps only its newest few, not in megabytes of the kernel's
      beast::error_code ignored;
      stream_.socket().set_option(net::socket_base::send_buffer_size(256 * 1024), ignored);
      auto c = std::make_shared<Client>(srv_, stream_.release_socket());
      c->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return respond(http::status::method_not_allowed, "catsim-view: only GET and HEAD\n", req.keep_alive());
    std::string rel = assetPath(std::string(req.target()));
    if (rel.empty()) return respond(http::status::bad_request, "catsim-view: not a path of the page\n", false);
    std::error_code fe;
    fs::path p = fs::weakly_canonical(srv_.root / rel, fe);
    auto rs = srv_.root.string(), ps = p.string();
    if (fe || srv_.root.empty() || ps.compare(0, rs.size(), rs) != 0 ||
        (ps.size() > rs.size() && ps[rs.size()] != '/') || !fs::is_regular_file(p, fe))
      return respond(http::status::not_found, "catsim-view: no such file\n", req.keep_alive());
    std::ifstream in(p, std::ios::binary);
    std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    res->set(http::field::server, "catsim-view");
    res->set(http::field::content_type, mimeType(ps));
    res->set(http::field::cache_control, "no-cache");
    res->set("X-Content-Type-Options", "nosniff");
    res->keep_alive(req.keep_alive());
    bool head = req.method() == http::verb::head;
    res->content_length(body.size());
    if (!head) res->body() = std::move(body);
    send(res, head);
  }

  void respond(http::status st, const std::string& text, bool keep) {
    auto res = std::make_shared<http::response<http::string_body>>(st, 11);
    res->set(http::field::server, "catsim-view");
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->keep_alive(keep);
    res->body() = text;
    res->prepare_payload();
    send(res, false);
  }

  void send(std::shared_ptr<http::response<http::string_body>> res, bool head) {
    bool keep = res->keep_alive();
    auto done = [self = shared_from_this(), res, keep](beast::error_code ec, size_t) {
      if (ec || !keep) return self->shut();
      self->read();
    };
    if (head) {
      auto sr = std::make_shared<http::response_serializer<http::string_body>>(*res);
      http::async_write_header(stream_, *sr, [sr, done](beast::error_code ec, size_t n) { done(ec, n); });
    } else {
      http::async_write(stream_, *res, done);
    }
  }

  void shut() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  Server::Impl& srv_;
  beast::tcp_stream stream_;
  beast::flat_buffer buf_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void Server::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket sock) {
    if (!acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(*this, std::move(sock))->read();
    accept();
  });
}

json Server::Impl::advertiseJson(const std::vector<Channel>& list) const {
  json chans = json::array();
  for (auto& c : list)
    chans.push_back(
        {{"id", c.id}, {"topic", c.topic}, {"encoding", "ros1"}, {"schemaName", c.type}, {"schema", c.schema}});
  return {{"op", "advertise"}, {"channels", chans}};
}

void Server::Impl::wantedChanged() {
  std::set<uint32_t> want;
  for (auto& c : clients)
    for (auto& [id, ch] : c->subs) want.insert(ch);
  src.want(want);
}

void Server::Impl::subscribed(Client& c, uint32_t sub, uint32_t channel) {
  // what was last sent on it: a late subscriber sees the world and the cars at once
  auto it = latest.find(channel);
  if (it == latest.end()) return;
  c.send(Out{true, dataHead(sub, it->second.first), it->second.second, sub});
}

void Server::Impl::channels(std::vector<Channel> all) {
  net::post(ioc, [this, all = std::move(all)] {
    std::vector<Channel> added;
    std::vector<uint32_t> removed;
    std::map<uint32_t, Channel> next;
    for (auto& c : all) next[c.id] = c;
    for (auto& [id, c] : chans)
      if (!next.count(id) || !(next[id] == c)) removed.push_back(id);
    for (auto& [id, c] : next)
      if (!chans.count(id) || !(chans[id] == c)) added.push_back(c);
    if (added.empty() && removed.empty()) return;
    chans = std::move(next);
    for (auto id : removed) latest.erase(id);
    for (auto& c : clients) {
      if (!removed.empty()) {
        c->sendJson({{"op", "unadvertise"}, {"channelIds", removed}});
        for (auto it = c->subs.begin(); it != c->subs.end();)
          it = std::count(removed.begin(), removed.end(), it->second) ? c->subs.erase(it) : std::next(it);
      }
      if (!added.empty()) c->sendJson(advertiseJson(added));
    }
    if (!removed.empty()) wantedChanged();
  });
}

void Server::Impl::message(uint32_t channel, int64_t t, std::shared_ptr<const std::string> bytes) {
  net::post(ioc, [this, channel, t, bytes = std::move(bytes)] {
    if (!chans.count(channel)) return;
    latest[channel] = {t, bytes};
    for (auto& c : clients)
      for (auto& [sid, ch] : c->subs)
        if (ch == channel) c->send(Out{true, dataHead(sid, t), bytes, sid});
  });
}

void Server::Impl::time(int64_t t) {
  net::post(ioc, [this, t] {
    last_time = t;
    std::string head = timeFrame(t);
    for (auto& c : clients) c->send(Out{true, head, nullptr});
  });
}

void Server::Impl::status(int level, const std::string& text) {
  net::post(ioc, [this, level, text] {
    for (auto& c : clients) c->status(level, text);
  });
}

Server::Server(ServerOptions o, Source& src) : impl_(std::make_unique<Impl>(std::move(o), src)) {}
Server::~Server() {
  stop();
}

void Server::start() {
  auto& i = *impl_;
  beast::error_code ec;
  auto addr = net::ip::make_address(i.opt.bind, ec);
  if (ec) throw Error("--bind " + i.opt.bind + ": not an IP address");
  tcp::endpoint ep(addr, i.opt.port);
  std::string where = (addr.is_v6() ? "[" + i.opt.bind + "]" : i.opt.bind) + ":" + std::to_string(i.opt.port);
  i.acceptor.open(ep.protocol(), ec);
  if (!ec) i.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) i.acceptor.bind(ep, ec);
  if (!ec) i.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw Error("cannot listen on " + where + ": " + ec.message() +
                (ec == net::error::address_in_use ? " (another --port?)" : ""));
  if (!i.opt.assets.empty()) {
    std::error_code fe;
    i.root = fs::canonical(i.opt.assets, fe);
    if (fe) throw Error("the page's folder " + i.opt.assets + ": " + fe.message());
  }
  i.accept();
  i.thread = std::thread([&i] { i.ioc.run(); });
}

uint16_t Server::port() const {
  return impl_->acceptor.local_endpoint().port();
}

Sink& Server::sink() {
  return *impl_;
}

void Server::stop() {
  auto& i = *impl_;
  if (!i.thread.joinable()) return;
  net::post(i.ioc, [&i] {
    beast::error_code ec;
    i.acceptor.close(ec);
    for (auto& c : std::set<std::shared_ptr<Client>>(i.clients)) c->close();
  });
  // a client that does not answer the close handshake gets a moment, then the loop stops
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  i.ioc.stop();
  i.thread.join();
}

}  // namespace catsim::view
