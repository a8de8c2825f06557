#include "orchestrator/peers.hpp"

#include <fmt/format.h>

#include "common/error/error.hpp"
#include "common/log/log.hpp"
#include "common/protocol/envelope.hpp"
#include "common/trace/trace.hpp"
#include "common/transport/socket.hpp"
#include "messages.pb.h"

namespace dfb::orchestrator {
namespace v1 = protocol::v1;

Peers::Peers(transport::Hub& hub, std::string run_id) : hub_(hub), run_id_(std::move(run_id)) {}
Peers::~Peers() = default;

void Peers::record_to(const std::string& dir, bool compress) {
  for (const auto& [role, p] : peers_)
    traces_[role] = std::make_unique<trace::Writer>(dir + "/" + role + ".trace", compress);
}

std::uint64_t Peers::trace_bytes() const {
  std::uint64_t n = 0;
  for (const auto& [role, t] : traces_) n += t->bytes_written();
  return n;
}

std::uint64_t Peers::message_bytes() const {
  std::uint64_t n = 0;
  for (const auto& [role, t] : traces_) n += t->message_bytes();
  return n;
}

Peer& Peers::add(const std::string& role) {
  auto p = std::make_unique<Peer>();
  p->role = role;
  p->session = std::make_unique<protocol::Session>(run_id_, role);
  return *(peers_[role] = std::move(p));
}

std::vector<std::string> Peers::roles() const {
  std::vector<std::string> out;
  for (const auto& [role, p] : peers_) out.push_back(role);
  return out;
}

void Peers::send(const std::string& role, v1::Envelope& env, std::string awaiting) {
  Peer& p = at(role);
  p.session->stamp(env);
  p.awaiting = std::move(awaiting);
  p.sent_at = Clock::now();
  if (auto t = traces_.find(role); t != traces_.end()) {
    const std::string bytes = env.SerializeAsString();
    t->second->write(trace::Direction::to_solver, current_window, bytes.data(), bytes.size());
  }
  try {
    hub_.send(role, env);
  } catch (const ProtocolError& e) {
    throw RunFailure(fmt::format("cannot send {} to solver {} at window {}: {}",
                                 protocol::body_name(env), role, current_window, e.what()));
  }
}

void Peers::check_children(const std::string& context) {
  for (auto& [role, p] : peers_) {
    if (!p->child || !p->child->exited()) continue;
    throw RunFailure(fmt::format("solver {} ({}, pid {}) {} {}; last lines of {}:\n{}", role,
                                 p->program.empty() ? p->child->argv()[0] : p->program,
                                 p->child->pid(), p->child->status_text(), context,
                                 p->child->log_path(), p->child->log_tail()));
  }
}

void Peers::pump(std::chrono::milliseconds slice) {
  transport::Received in;
  if (!hub_.receive(slice, in)) return;
  auto it = peers_.find(in.peer);
  if (it == peers_.end()) {
    // Not one of ours: refuse, say so, and go on (never crash on a stranger's bytes).
    v1::Envelope probe;
    std::string why;
    try {
      protocol::open_unsequenced(in.data(), in.size(), run_id_, in.peer, probe);
      why = fmt::format("refused a message of {} bytes from '{}': not a solver of this run",
                        in.size(), in.peer);
    } catch (const ProtocolError& e) {
      why = e.what();
    }
    log::warn(why);
    return;
  }
  Peer& p = *it->second;
  auto env = std::make_unique<v1::Envelope>();
  try {
    p.session->open(in.data(), in.size(), *env);
  } catch (const ProtocolError& e) {
    throw RunFailure(fmt::format("solver {} sent a malformed message at window {}: {}", p.role,
                                 current_window, e.what()));
  }
  if (auto t = traces_.find(p.role); t != traces_.end())
    t->second->write(trace::Direction::from_solver, current_window, in.data(), in.size());
  inbox_[p.role].push_back({std::move(env), Clock::now()});
}

std::unique_ptr<v1::Envelope> Peers::await(const std::string& role, int expected, double timeout_s,
                                           const volatile int& stop) {
  Peer& p = at(role);
  const auto deadline = p.sent_at + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(timeout_s));
  auto& queue = inbox_[role];
  while (queue.empty()) {
    if (stop)
      throw RunFailure(fmt::format("interrupted by signal {} at window {}", stop, current_window));
    check_children(fmt::format("while the orchestrator waited for its {}", p.awaiting));
    if (Clock::now() > deadline)
      throw RunFailure(
          fmt::format("solver {} (pid {}) did not send its {} within {} s "
                      "(solvers.timeout): it hangs or is too slow",
                      role, p.child ? p.child->pid() : 0, p.awaiting, timeout_s));
    pump(std::chrono::milliseconds(50));
  }
  Arrival a = std::move(queue.front());
  queue.pop_front();
  double round_trip = std::chrono::duration<double>(a.at - p.sent_at).count();
  p.timing.busy += round_trip;
  ++p.timing.requests;
  try {
    protocol::expect(*a.envelope, expected,
                     fmt::format("solver {} at window {}", role, current_window));
  } catch (const SolverError& e) {
    throw RunFailure(fmt::format("solver {} reported an error at window {}: {}{}", role,
                                 current_window, e.what(),
                                 e.where.empty() ? "" : " [" + e.where + "]"));
  } catch (const ProtocolError& e) {
    throw RunFailure(e.what());
  }
  return std::move(a.envelope);
}

void Peers::await_hellos(double timeout_s, const volatile int& stop) {
  for (auto& [role, p] : peers_) p->sent_at = Clock::now();
  for (auto& [role, p] : peers_) {
    p->awaiting = "Hello after start-up";
    auto env = await(role, v1::Envelope::kHello, timeout_s, stop);
    const auto& h = env->hello();
    if (h.role() != role)
      throw RunFailure(
          fmt::format("the program started for role {} says it plays '{}'", role, h.role()));
    p->program = h.program();
    p->program_version = h.program_version();
    p->capabilities.assign(h.capabilities().begin(), h.capabilities().end());
    p->said_hello = true;
    log::info(fmt::format("{}: {} {} (pid {})", role, h.program(), h.program_version(), h.pid()));
  }
}

void Peers::shutdown_all(const std::string& reason) {
  for (auto& [role, p] : peers_) {
    if (!p->child || p->child->exited()) continue;
    v1::Envelope env;
    env.mutable_shutdown()->set_reason(reason);
    try {
      send(role, env, "Goodbye");
    } catch (const RunFailure&) {
    }
  }
  const auto until = Clock::now() + std::chrono::seconds(3);
  for (auto& [role, p] : peers_) {
    if (!p->child) continue;
    while (!p->child->exited() && Clock::now() < until) {
      try {
        pump(std::chrono::milliseconds(20));
      } catch (const RunFailure&) {  // a garbled Goodbye changes nothing now
      }
    }
  }
  for (auto& [role, p] : peers_)
    if (p->child) p->child->stop(1.0);
}

}  // namespace dfb::orchestrator
