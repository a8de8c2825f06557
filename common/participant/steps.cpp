#include "common/participant/steps.hpp"

#include <fmt/format.h>

#include <chrono>

#include "common/error/error.hpp"
#include "common/participant/solver.hpp"
#include "common/protocol/payload.hpp"
#include "messages.pb.h"

namespace dfb::participant {

void run_advance(Solver& solver, const protocol::v1::Advance& a, data::Payload& inputs,
                 data::Payload& outputs, protocol::v1::Envelope& reply) {
  if (a.exchanges() == 0 || a.exchange() >= a.exchanges() || a.steps() == 0 || !(a.window_dt() > 0))
    throw ProtocolError(fmt::format("malformed Advance: exchange {} of {}, {} steps, window {} s",
                                    a.exchange(), a.exchanges(), a.steps(), a.window_dt()));
  Interval iv{a.window(), a.exchange(), a.exchanges(), a.window_dt(), a.steps(), a.report_fields()};
  protocol::from_proto(a.inputs(), inputs);
  outputs = data::Payload{};
  auto start = std::chrono::steady_clock::now();
  solver.advance(iv, inputs, outputs);
  Diagnostics d = solver.report();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto* r = reply.mutable_report();
  r->set_window(a.window());
  r->set_exchange(a.exchange());
  protocol::to_proto(outputs, *r->mutable_outputs());
  auto* diag = r->mutable_diagnostics();
  diag->set_stable_dt(d.stable.dt);
  diag->set_dt_criterion(d.stable.criterion);
  for (const auto& [k, v] : d.figures) (*diag->mutable_figures())[k] = v;
  diag->set_compute_seconds(seconds);
}

}  // namespace dfb::participant
