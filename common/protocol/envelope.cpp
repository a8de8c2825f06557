#include "common/protocol/envelope.hpp"

#include <fmt/format.h>

#include "common/error/error.hpp"
#include "messages.pb.h"

namespace dfb::protocol {

Session::Session(std::string run_id, std::string peer)
    : run_id_(std::move(run_id)), peer_(std::move(peer)) {}

void Session::stamp(v1::Envelope& e) {
  e.set_protocol_version(static_cast<v1::Version>(kVersion));
  e.set_run_id(run_id_);
  e.set_sequence(next_out_++);
}

void open_unsequenced(const void* data, std::size_t size, const std::string& run_id,
                      const std::string& peer, v1::Envelope& out) {
  if (size > static_cast<std::size_t>(INT32_MAX) ||
      !out.ParseFromArray(data, static_cast<int>(size)))
    throw ProtocolError(
        fmt::format("refused a message from '{}': {} bytes that are not a "
                    "dfb.protocol.v1.Envelope",
                    peer, size));
  if (static_cast<std::uint32_t>(out.protocol_version()) != kVersion)
    throw ProtocolError(
        fmt::format("refused a message from '{}': protocol version {}, expected "
                    "{} (are both programs from the same build?)",
                    peer, static_cast<int>(out.protocol_version()), kVersion));
  if (out.run_id() != run_id)
    throw ProtocolError(
        fmt::format("refused a message from '{}': run id '{}', expected '{}' "
                    "(a program of another run?)",
                    peer, out.run_id(), run_id));
}

void Session::open(const void* data, std::size_t size, v1::Envelope& out) {
  open_unsequenced(data, size, run_id_, peer_, out);
  if (out.sequence() != next_in_)
    throw ProtocolError(
        fmt::format("refused a message from '{}': sequence number {}, expected "
                    "{} (a message was lost, repeated or reordered)",
                    peer_, out.sequence(), next_in_));
  ++next_in_;
}

std::string body_name(const v1::Envelope& e) {
  switch (e.body_case()) {
    case v1::Envelope::kHello:
      return "Hello";
    case v1::Envelope::kConfigure:
      return "Configure";
    case v1::Envelope::kConfigured:
      return "Configured";
    case v1::Envelope::kAdvance:
      return "Advance";
    case v1::Envelope::kReport:
      return "Report";
    case v1::Envelope::kCheckpoint:
      return "Checkpoint";
    case v1::Envelope::kCheckpointDone:
      return "CheckpointDone";
    case v1::Envelope::kRestore:
      return "Restore";
    case v1::Envelope::kRestoreDone:
      return "RestoreDone";
    case v1::Envelope::kShutdown:
      return "Shutdown";
    case v1::Envelope::kGoodbye:
      return "Goodbye";
    case v1::Envelope::kError:
      return "Error";
    case v1::Envelope::BODY_NOT_SET:
      return "(empty)";
  }
  return "(unknown)";
}

void expect(const v1::Envelope& e, int expected, const std::string& context) {
  if (e.body_case() == expected) return;
  if (e.body_case() == v1::Envelope::kError)
    throw SolverError(e.error().reason(), e.error().where());
  v1::Envelope probe;
  switch (expected) {
    case v1::Envelope::kHello:
      probe.mutable_hello();
      break;
    case v1::Envelope::kConfigured:
      probe.mutable_configured();
      break;
    case v1::Envelope::kReport:
      probe.mutable_report();
      break;
    case v1::Envelope::kCheckpointDone:
      probe.mutable_checkpoint_done();
      break;
    case v1::Envelope::kRestoreDone:
      probe.mutable_restore_done();
      break;
    case v1::Envelope::kGoodbye:
      probe.mutable_goodbye();
      break;
    default:
      break;
  }
  throw ProtocolError(
      fmt::format("{}: expected {}, got {}", context, body_name(probe), body_name(e)));
}

}  // namespace dfb::protocol
