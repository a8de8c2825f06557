// The verbs of the protocol loop that the replay driver shares with it, so a replayed solver
// is driven exactly as in a live run. Internal to common/participant.
#pragma once

namespace dfb::protocol::v1 {
class Advance;
class Envelope;
}  // namespace dfb::protocol::v1
namespace dfb::data {
struct Payload;
}

namespace dfb::participant {

class Solver;

// Checks the Advance, runs it on `solver` and fills `reply` with the Report. `inputs` and
// `outputs` are scratch space kept by the caller between calls. Throws ProtocolError for a
// malformed Advance, and whatever the solver throws.
void run_advance(Solver& solver, const protocol::v1::Advance& advance, data::Payload& inputs,
                 data::Payload& outputs, protocol::v1::Envelope& reply);

}  // namespace dfb::participant
