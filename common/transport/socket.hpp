// The transport: ZeroMQ ROUTER (orchestrator, binds) and DEALER (solver, connects) sockets
// carrying one serialized protobuf message per ZeroMQ message. Why this pattern: see
// docs/protocol.md ("Transport"). Headers stay free of zmq.hpp and generated code.
#pragma once

#include <chrono>
#include <memory>
#include <string>

namespace google::protobuf {
class MessageLite;
}

namespace dfb::transport {

struct Impl;

// CurveZMQ keys of one run, as Z85 text (40 characters each). The orchestrator makes them per
// run; the solvers get the server's public key and the client pair from a key file (mode 0600)
// named on their command line, never the keys themselves (the command line is public).
struct CurveKeys {
  std::string server_public, server_secret, client_public, client_secret;
};
CurveKeys make_curve_keys();  // throws ProtocolError if this libzmq lacks CURVE
// The client's part (server public, client public, client secret), one per line.
void write_client_keys(const std::string& path, const CurveKeys& keys);
CurveKeys read_client_keys(const std::string& path);  // throws ProtocolError naming the file

// One received message. Owns its bytes until the next receive into it or its destruction.
class Received {
 public:
  Received();
  ~Received();
  Received(Received&&) noexcept;
  Received& operator=(Received&&) noexcept;
  const void* data() const;
  std::size_t size() const;
  std::string peer;  // routing id of the sender (Hub side); empty on the Link side

 private:
  friend class Hub;
  friend class Link;
  struct Buffer;
  std::unique_ptr<Buffer> buffer_;
};

// The orchestrator's socket: binds `endpoint` (ipc://PATH or tcp://HOST:PORT, port 0 = any free
// port) and talks to many solvers, each known by its routing id (its role).
class Hub {
 public:
  // With `curve`, the socket is a CURVE server that admits only the run's client key; every
  // other peer is refused in the handshake and logged (a ZAP handler thread).
  explicit Hub(const std::string& endpoint, const CurveKeys* curve = nullptr);
  ~Hub();
  Hub(const Hub&) = delete;
  Hub& operator=(const Hub&) = delete;
  std::string endpoint() const;  // the bound endpoint, with the real port for tcp://...:0
  // Serializes `message` straight into a ZeroMQ frame and sends it to `peer`. Throws
  // ProtocolError if no peer of that routing id is connected.
  void send(const std::string& peer, const google::protobuf::MessageLite& message);
  // Waits at most `timeout` for one message; false if none came.
  bool receive(std::chrono::milliseconds timeout, Received& out);

 private:
  std::unique_ptr<Impl> impl_;
};

// A solver's socket: connects to the orchestrator's endpoint with routing id `identity`.
class Link {
 public:
  Link(const std::string& endpoint, const std::string& identity, const CurveKeys* curve = nullptr);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  void send(const google::protobuf::MessageLite& message);
  bool receive(std::chrono::milliseconds timeout, Received& out);

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace dfb::transport
