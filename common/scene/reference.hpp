// Prints the scene reference (docs/scene-reference.md) from the schema declaration.
#pragma once

#include <string>

namespace dfb::scene {

class Schema;
std::string reference_markdown(const Schema& schema);

}  // namespace dfb::scene
