// The solvers of a run as the orchestrator sees them: their processes, envelope sessions,
// messages that arrived before they were awaited, and where their wall time went.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "orchestrator/process.hpp"

namespace dfb::protocol {
class Session;
namespace v1 {
class Envelope;
}
}  // namespace dfb::protocol
namespace dfb::transport {
class Hub;
}
namespace dfb::trace {
class Writer;
}

namespace dfb::orchestrator {

using Clock = std::chrono::steady_clock;

// Why a run stopped early; the message names the solver, the window and the reason.
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Timing {
  double compute = 0;   // s, as reported by the solver
  double exchange = 0;  // s, round trips minus compute: serialization, transport, parsing
  double busy = 0;      // s, sum of round trips
  std::uint64_t requests = 0;
};

struct Peer {
  std::string role, program, program_version;
  std::vector<std::string> capabilities;
  std::unique_ptr<Child> child;
  std::unique_ptr<protocol::Session> session;
  bool said_hello = false;
  Clock::time_point sent_at{};
  std::string awaiting;  // what we wait for, for timeout messages ("Report for window 3")
  Timing timing;
};

struct Arrival {
  std::unique_ptr<protocol::v1::Envelope> envelope;
  Clock::time_point at;
};

class Peers {
 public:
  Peers(transport::Hub& hub, std::string run_id);
  ~Peers();
  Peer& add(const std::string& role);
  Peer& at(const std::string& role) { return *peers_.at(role); }
  bool has(const std::string& role) const { return peers_.count(role) > 0; }
  std::vector<std::string> roles() const;

  // Sends `env` (stamped here) to `role`, noting what reply is awaited.
  void send(const std::string& role, protocol::v1::Envelope& env, std::string awaiting);
  // Waits for the next message from `role` of body case `expected`; receives (and queues)
  // messages of other roles meanwhile. Throws RunFailure on a timeout, a dead child, a solver
  // Error, an unexpected message, or when `stop_requested` becomes non-zero.
  std::unique_ptr<protocol::v1::Envelope> await(const std::string& role, int expected,
                                                double timeout_s, const volatile int& stop);
  // The first message of a newly started solver (its Hello).
  void await_hellos(double timeout_s, const volatile int& stop);
  // Sends Shutdown to every live solver, waits briefly for Goodbye, and stops every process.
  void shutdown_all(const std::string& reason);
  std::uint64_t current_window = 0;
  // Records every message to and from each solver in DIR/<role>.trace from now on, each
  // message deflated on its own if `compress`.
  void record_to(const std::string& dir, bool compress);
  std::uint64_t trace_bytes() const;    // the trace files' sizes
  std::uint64_t message_bytes() const;  // the recorded messages' own sizes (uncompressed)

 private:
  void pump(std::chrono::milliseconds slice);  // receive one message if any, into the inbox
  void check_children(const std::string& context);
  transport::Hub& hub_;
  std::string run_id_;
  std::map<std::string, std::unique_ptr<Peer>> peers_;
  std::map<std::string, std::deque<Arrival>> inbox_;
  std::map<std::string, std::unique_ptr<trace::Writer>> traces_;
};

}  // namespace dfb::orchestrator
