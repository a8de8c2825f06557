#include "common/transport/socket.hpp"

#include <fmt/format.h>
#include <google/protobuf/message_lite.h>

#include <zmq.hpp>

#include "common/error/error.hpp"

namespace dfb::transport {

struct Received::Buffer {
  zmq::message_t message;
};

Received::Received() : buffer_(std::make_unique<Buffer>()) {}
Received::~Received() = default;
Received::Received(Received&&) noexcept = default;
Received& Received::operator=(Received&&) noexcept = default;
const void* Received::data() const { return buffer_->message.data(); }
std::size_t Received::size() const { return buffer_->message.size(); }

struct Impl {
  zmq::context_t context{1};
  zmq::socket_t socket;
  std::string endpoint;
  Impl(zmq::socket_type type) : socket(context, type) {
    socket.set(zmq::sockopt::linger, 1000);  // flush pending replies on close, never hang
  }
};

namespace {

zmq::message_t serialize(const google::protobuf::MessageLite& message) {
  const std::size_t size = message.ByteSizeLong();
  zmq::message_t frame(size);
  if (!message.SerializeToArray(frame.data(), static_cast<int>(size)))
    throw ProtocolError(fmt::format("could not serialize a {} of {} bytes",
                                    message.GetTypeName(), size));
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

Hub::Hub(const std::string& endpoint) : impl_(std::make_unique<Impl>(zmq::socket_type::router)) {
  impl_->socket.set(zmq::sockopt::router_mandatory, 1);  // unknown peer: error, not silence
  try {
    impl_->socket.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw ProtocolError(fmt::format("cannot bind {}: {}", endpoint, e.what()));
  }
  impl_->endpoint = impl_->socket.get(zmq::sockopt::last_endpoint);
}

Hub::~Hub() = default;
std::string Hub::endpoint() const { return impl_->endpoint; }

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

Link::Link(const std::string& endpoint, const std::string& identity)
    : impl_(std::make_unique<Impl>(zmq::socket_type::dealer)) {
  impl_->socket.set(zmq::sockopt::routing_id, identity);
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
