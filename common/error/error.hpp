// The project's exception types. Every message is written for a person: what is wrong, where,
// and how to fix it.
#pragma once

#include <stdexcept>
#include <string>

namespace dfb {

// A scene file that cannot be run: the message starts with "FILE:LINE:COLUMN: KEY".
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A message that breaks the protocol (bad envelope, wrong type, malformed payload).
struct ProtocolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A solver that cannot go on (divergence, unsupported request); `where` names the place.
struct SolverError : std::runtime_error {
  SolverError(const std::string& what, std::string where_ = {})
      : std::runtime_error(what), where(std::move(where_)) {}
  std::string where;
};

}  // namespace dfb
