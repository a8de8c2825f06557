// Envelope checks of the protocol: every message carries the protocol version, the run id and
// a sequence number per sender; a message that breaks any of them, fails to parse or is of an
// unexpected type is refused with a ProtocolError that says what was expected.
#pragma once

#include <cstdint>
#include <string>

namespace dfb::protocol::v1 {
class Envelope;
}

namespace dfb::protocol {

inline constexpr std::uint32_t kVersion = 1;

// The envelope state of one direction pair with one peer: what we stamp on what we send, and
// what we expect on what we receive.
class Session {
 public:
  Session(std::string run_id, std::string peer);
  // Sets version, run id and the next outgoing sequence number.
  void stamp(v1::Envelope& envelope);
  // Parses `size` bytes into `out` and checks version, run id and sequence number.
  void open(const void* data, std::size_t size, v1::Envelope& out);
  const std::string& peer() const { return peer_; }
  const std::string& run_id() const { return run_id_; }
  std::uint64_t next_incoming() const { return next_in_; }

 private:
  std::string run_id_, peer_;
  std::uint64_t next_out_ = 1, next_in_ = 1;
};

// Parses and checks version and run id only (for the first message of an unknown peer).
void open_unsequenced(const void* data, std::size_t size, const std::string& run_id,
                      const std::string& peer, v1::Envelope& out);

// "Report", "Hello", ... or "(empty)".
std::string body_name(const v1::Envelope& envelope);

// Throws ProtocolError unless `envelope` holds `expected` ("Report from dem at window 3:
// expected Report, got Hello"); an Error body is turned into a SolverError carrying its reason.
void expect(const v1::Envelope& envelope, int expected_body_case, const std::string& context);

}  // namespace dfb::protocol
