#include "common/transport/socket.hpp"

#include <fmt/format.h>
#include <google/protobuf/message_lite.h>
#include <sys/stat.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <zmq.hpp>

#include "common/error/error.hpp"
#include "common/log/log.hpp"

namespace dfb::transport {

struct Received::Buffer {
  zmq::message_t message;
};

Received::Received() : buffer_(std::make_unique<Buffer>()) {}
Received::~Received() = default;
Received::Received(Received&&) noexcept = default;
Received& Received::operator=(Received&&) noexcept = default;
const void* Received::data() const {
  return buffer_->message.data();
}
std::size_t Received::size() const {
  return buffer_->message.size();
}

// The ZAP handler (RFC 27) of a CURVE server: admits exactly one client public key.
class Authenticator {
 public:
  Authenticator(zmq::context_t& ctx, const std::string& client_public)
      : socket_(ctx, zmq::socket_type::rep) {
    socket_.bind("inproc://zeromq.zap.01");
    allowed_.resize(32);
    zmq_z85_decode(reinterpret_cast<std::uint8_t*>(allowed_.data()), client_public.c_str());
    thread_ = std::thread([this] { serve(); });
  }
  ~Authenticator() {
    stop_ = true;
    thread_.join();
  }

 private:
  void serve() {
    while (!stop_) {
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, std::chrono::milliseconds(100)) <= 0) continue;
      std::vector<zmq::message_t> frames;
      do {
        frames.emplace_back();
        (void)socket_.recv(frames.back(), zmq::recv_flags::none);
      } while (frames.back().more());
      if (frames.size() < 6) continue;
      const std::string address = frames[3].to_string(), mechanism = frames[5].to_string();
      const bool ok =
          mechanism == "CURVE" && frames.size() >= 7 && frames[6].to_string() == allowed_;
      if (!ok)
        log::warn(fmt::format("refused an unauthenticated peer from {} (mechanism {}{})", address,
                              mechanism, mechanism == "CURVE" ? ", unknown client key" : ""));
      const char* code = ok ? "200" : "400";
      socket_.send(zmq::str_buffer("1.0"), zmq::send_flags::sndmore);
      socket_.send(frames[1], zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(code, 3), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string(ok ? "OK" : "unknown client key")),
                   zmq::send_flags::sndmore);
      socket_.send(zmq::str_buffer(""), zmq::send_flags::sndmore);
      socket_.send(zmq::str_buffer(""), zmq::send_flags::none);
    }
  }
  zmq::socket_t socket_;
  std::string allowed_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Impl {
  zmq::context_t context{1};
  std::unique_ptr<Authenticator> auth;  // before the socket: destroyed after it
  zmq::socket_t socket;
  std::string endpoint;
  Impl(zmq::socket_type type) : socket(context, type) {
    socket.set(zmq::sockopt::linger, 1000);  // flush pending replies on close, never hang
  }
};

CurveKeys make_curve_keys() {
  if (!zmq_has("curve")) throw ProtocolError("this libzmq has no CURVE security; tcp is refused");
  CurveKeys k;
  char pub[41], sec[41];
  zmq_curve_keypair(pub, sec);
  k.server_public = pub;
  k.server_secret = sec;
  zmq_curve_keypair(pub, sec);
  k.client_public = pub;
  k.client_secret = sec;
  return k;
}

void write_client_keys(const std::string& path, const CurveKeys& k) {
  {
    std::ofstream out(path, std::ios::trunc);
    out << k.server_public << "\n" << k.client_public << "\n" << k.client_secret << "\n";
    if (!out) throw ProtocolError(path + ": cannot write the key file");
  }
  ::chmod(path.c_str(), 0600);
}

CurveKeys read_client_keys(const std::string& path) {
  std::ifstream in(path);
  CurveKeys k;
  if (!(in >> k.server_public >> k.client_public >> k.client_secret) ||
      k.server_public.size() != 40 || k.client_public.size() != 40 || k.client_secret.size() != 40)
    throw ProtocolError(path + ": not a key file (three Z85 keys of 40 characters, one per line)");
  return k;
}

namespace {

zmq::message_t serialize(const google::protobuf::MessageLite& message) {
  const std::size_t size = message.ByteSizeLong();
  zmq::message_t frame(size);
  if (!message.SerializeToArray(frame.data(), static_cast<int>(size)))
    throw ProtocolError(
        fmt::format("could not serialize a {} of {} bytes", message.GetTypeName(), size));
  return frame;
}

bool poll_in(zmq::socket_t& socket, std::chrono::milliseconds timeout) {
  zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
  try {
    return zmq::poll(&item, 1, timeout) > 0;
  } catch (const zmq::error_t& e) {
    if (e.num() == EINTR) return false;  // a signal: the caller checks its stop flag and retries
    throw ProtocolError(std::string("poll failed: ") + e.what());
  }
}

}  // namespace

Hub::Hub(const std::string& endpoint, const CurveKeys* curve)
    : impl_(std::make_unique<Impl>(zmq::socket_type::router)) {
  impl_->socket.set(zmq::sockopt::router_mandatory, 1);  // unknown peer: error, not silence
  if (curve) {
    impl_->auth = std::make_unique<Authenticator>(impl_->context, curve->client_public);
    impl_->socket.set(zmq::sockopt::curve_server, 1);
    impl_->socket.set(zmq::sockopt::curve_secretkey, curve->server_secret);
    impl_->socket.set(zmq::sockopt::zap_domain, "dfb");
  }
  try {
    impl_->socket.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(fmt::format("cannot bind {}: {}", endpoint, e.what()));
  }
  impl_->endpoint = impl_->socket.get(zmq::sockopt::last_endpoint);
}

Hub::~Hub() = default;
std::string Hub::endpoint() const {
  return impl_->endpoint;
}

void Hub::send(const std::string& peer, const google::protobuf::MessageLite& message) {
  zmq::message_t frame = serialize(message);
  try {
    impl_->socket.send(zmq::buffer(peer), zmq::send_flags::sndmore);
    impl_->socket.send(frame, zmq::send_flags::none);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(fmt::format("cannot send to '{}': {}", peer, e.what()));
  }
}

bool Hub::receive(std::chrono::milliseconds timeout, Received& out) {
  if (!poll_in(impl_->socket, timeout)) return false;
  zmq::message_t id;
  (void)impl_->socket.recv(id, zmq::recv_flags::none);
  out.peer = id.to_string();
  (void)impl_->socket.recv(out.buffer_->message, zmq::recv_flags::none);
  // A peer that sends several frames breaks the protocol; drop the rest so the next receive
  // starts at a message boundary, and keep only the first (it will fail to parse or be refused).
  while (out.buffer_->message.more()) {
    zmq::message_t extra;
    (void)impl_->socket.recv(extra, zmq::recv_flags::none);
    if (!extra.more()) break;
  }
  return true;
}

Link::Link(const std::string& endpoint, const std::string& identity, const CurveKeys* curve)
    : impl_(std::make_unique<Impl>(zmq::socket_type::dealer)) {
  impl_->socket.set(zmq::sockopt::routing_id, identity);
  if (curve) {
    impl_->socket.set(zmq::sockopt::curve_serverkey, curve->server_public);
    impl_->socket.set(zmq::sockopt::curve_publickey, curve->client_public);
    impl_->socket.set(zmq::sockopt::curve_secretkey, curve->client_secret);
  }
  try {
    impl_->socket.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(fmt::format("cannot connect to {}: {}", endpoint, e.what()));
  }
  impl_->endpoint = endpoint;
}

Link::~Link() = default;

void Link::send(const google::protobuf::MessageLite& message) {
  zmq::message_t frame = serialize(message);
  impl_->socket.send(frame, zmq::send_flags::none);
}

bool Link::receive(std::chrono::milliseconds timeout, Received& out) {
  if (!poll_in(impl_->socket, timeout)) return false;
  out.peer.clear();
  (void)impl_->socket.recv(out.buffer_->message, zmq::recv_flags::none);
  while (out.buffer_->message.more()) {
    zmq::message_t extra;
    (void)impl_->socket.recv(extra, zmq::recv_flags::none);
    if (!extra.more()) break;
  }
  return true;
}

}  // namespace dfb::transport
