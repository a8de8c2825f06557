// Unit tests of the envelope checks: version, run id, sequence, parse failures, body types.
#include "common/protocol/envelope.hpp"

#include <gtest/gtest.h>

#include "common/error/error.hpp"
#include "messages.pb.h"

namespace {
using namespace dfb;
namespace v1 = protocol::v1;

std::string wire(v1::Envelope& e, protocol::Session& sender) {
  sender.stamp(e);
  return e.SerializeAsString();
}

v1::Envelope hello() {
  v1::Envelope e;
  e.mutable_hello()->set_role("dem");
  return e;
}

TEST(Envelope, AcceptsInOrderMessagesOfTheRun) {
  protocol::Session out("run-a", "x"), in("run-a", "dem");
  for (int i = 0; i < 3; ++i) {
    auto e = hello();
    std::string bytes = wire(e, out);
    v1::Envelope got;
    in.open(bytes.data(), bytes.size(), got);
    EXPECT_EQ(got.sequence(), static_cast<std::uint64_t>(i + 1));
  }
  EXPECT_EQ(in.next_incoming(), 4u);
}

TEST(Envelope, RefusesAnotherRunId) {
  protocol::Session out("run-b", "x"), in("run-a", "dem");
  auto e = hello();
  std::string bytes = wire(e, out);
  v1::Envelope got;
  try {
    in.open(bytes.data(), bytes.size(), got);
    FAIL() << "accepted a message of another run";
  } catch (const ProtocolError& err) {
    EXPECT_STREQ(err.what(),
                 "refused a message from 'dem': run id 'run-b', expected 'run-a' "
                 "(a program of another run?)");
  }
}

TEST(Envelope, RefusesAnotherProtocolVersion) {
  protocol::Session in("run-a", "dem");
  v1::Envelope e = hello();
  e.set_run_id("run-a");
  e.set_sequence(1);
  e.set_protocol_version(static_cast<v1::Version>(2));
  std::string bytes = e.SerializeAsString();
  v1::Envelope got;
  EXPECT_THROW(
      {
        try {
          in.open(bytes.data(), bytes.size(), got);
        } catch (const ProtocolError& err) {
          EXPECT_NE(std::string(err.what()).find("protocol version 2, expected 1"),
                    std::string::npos);
          throw;
        }
      },
      ProtocolError);
}

TEST(Envelope, RefusesALostOrRepeatedMessage) {
  protocol::Session out("r", "x"), in("r", "shell");
  auto first = hello(), second = hello();
  std::string a = wire(first, out), b = wire(second, out);
  v1::Envelope got;
  try {
    in.open(b.data(), b.size(), got);  // message 1 never arrived
    FAIL();
  } catch (const ProtocolError& err) {
    EXPECT_NE(std::string(err.what()).find("sequence number 2, expected 1"), std::string::npos);
  }
  in.open(a.data(), a.size(), got);
  EXPECT_THROW(in.open(a.data(), a.size(), got), ProtocolError);  // repeated
}

TEST(Envelope, RefusesGarbageWithoutCrashing) {
  protocol::Session in("r", "lbm");
  const char garbage[] = "\xff\xff\xff\xff\x0f not a protobuf";
  v1::Envelope got;
  try {
    in.open(garbage, sizeof garbage, got);
    FAIL();
  } catch (const ProtocolError& err) {
    EXPECT_NE(std::string(err.what()).find("bytes that are not a dfb.protocol.v1.Envelope"),
              std::string::npos);
  }
}

TEST(Envelope, ExpectNamesBothTypes) {
  auto e = hello();
  try {
    protocol::expect(e, v1::Envelope::kReport, "solver dem at window 3");
    FAIL();
  } catch (const ProtocolError& err) {
    EXPECT_STREQ(err.what(), "solver dem at window 3: expected Report, got Hello");
  }
}

TEST(Envelope, ExpectTurnsAnErrorBodyIntoSolverError) {
  v1::Envelope e;
  e.mutable_error()->set_reason("NaN in cell (3, 4, 5)");
  e.mutable_error()->set_where("step 17");
  try {
    protocol::expect(e, v1::Envelope::kReport, "ctx");
    FAIL();
  } catch (const SolverError& err) {
    EXPECT_STREQ(err.what(), "NaN in cell (3, 4, 5)");
    EXPECT_EQ(err.where, "step 17");
  }
}

}  // namespace
