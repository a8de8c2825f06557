// A solver whose physics is not there yet: it speaks the protocol and refuses every scene with
// a message naming what is missing and which substitute to use instead. Nothing is faked.
#pragma once

#include <memory>
#include <string>

namespace dfb::participant {

class Solver;
std::unique_ptr<Solver> unavailable(const std::string& program, const std::string& role,
                                    const std::string& missing);

}  // namespace dfb::participant
