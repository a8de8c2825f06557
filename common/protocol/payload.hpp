// Conversion between the plain bulk structs (common/data/bulk.hpp) and their messages.
#pragma once

namespace dfb::protocol::v1 {
class Payload;
}
namespace dfb::data {
struct Payload;
}

namespace dfb::protocol {

void to_proto(const data::Payload& in, v1::Payload& out);
// Throws ProtocolError if an array's length does not match its id list.
void from_proto(const v1::Payload& in, data::Payload& out);

}  // namespace dfb::protocol
