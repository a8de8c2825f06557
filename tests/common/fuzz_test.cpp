// Seeded mutation tests of the two parsers that read untrusted bytes: the message decoder
// (envelope + payload) and the scene parser. Every mutant must be either accepted or refused
// with the project's own error type (ProtocolError, SceneError): never a crash, a hang or a
// stray exception. Runs under ASan/UBSan in the sanitizer build.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "common/data/bulk.hpp"
#include "common/error/error.hpp"
#include "common/protocol/envelope.hpp"
#include "common/protocol/payload.hpp"
#include "common/scene/scene.hpp"
#include "messages.pb.h"

namespace {
using namespace dfb;
namespace v1 = protocol::v1;

std::string mutate(std::string s, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 4), byte(0, 255);
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    if (s.empty()) s.push_back(static_cast<char>(byte(rng)));
    std::size_t at = rng() % s.size();
    switch (kind(rng)) {
      case 0:
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;  // bit flip
      case 1:
        s[at] = static_cast<char>(byte(rng));
        break;  // random byte
      case 2:
        s.erase(at, 1 + rng() % 8);
        break;  // delete
      case 3:
        s.insert(at, std::string(1 + rng() % 4, static_cast<char>(byte(rng))));
        break;
      case 4:
        s.resize(at);
        break;  // truncate
    }
  }
  return s;
}

std::vector<std::string> seed_messages() {
  std::vector<std::string> out;
  protocol::Session sender("run-x", "o");
  v1::Envelope hello;
  hello.mutable_hello()->set_role("dem");
  hello.mutable_hello()->add_capabilities("checkpoint");
  sender.stamp(hello);
  out.push_back(hello.SerializeAsString());
  v1::Envelope adv;
  auto* a = adv.mutable_advance();
  a->set_window(7);
  a->set_exchanges(2);
  a->set_steps(3);
  a->set_window_dt(1e-3);
  auto* g = a->mutable_inputs()->mutable_grains();
  for (int i = 0; i < 4; ++i) {
    g->add_id(i);
    g->add_radius(0.1);
    g->add_mass(1);
    for (int d = 0; d < 3; ++d) {
      g->add_position(d);
      g->add_velocity(d);
      g->add_angular_velocity(d);
    }
  }
  auto* n = a->mutable_inputs()->mutable_node_loads();
  n->add_id(3);
  n->add_force(1);
  n->add_force(2);
  n->add_force(3);
  sender.stamp(adv);
  out.push_back(adv.SerializeAsString());
  v1::Envelope rep;
  (*rep.mutable_report()->mutable_diagnostics()->mutable_figures())["mass"] = 1.0;
  sender.stamp(rep);
  out.push_back(rep.SerializeAsString());
  return out;
}

TEST(Fuzz, MessageDecoderRefusesMutantsCleanly) {
  std::mt19937_64 rng(20261213);
  const auto seeds = seed_messages();
  int accepted = 0, refused = 0;
  for (int i = 0; i < 30000; ++i) {
    const std::string bytes = mutate(seeds[i % seeds.size()], rng);
    protocol::Session receiver("run-x", "fuzz");
    v1::Envelope env;
    try {
      receiver.open(bytes.data(), bytes.size(), env);
      if (env.has_advance()) {
        data::Payload p;
        protocol::from_proto(env.advance().inputs(), p);
      }
      ++accepted;
    } catch (const ProtocolError&) {
      ++refused;
    }
  }
  // Both outcomes must occur, or the mutator is not exercising the decoder.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 1000);
}

TEST(Fuzz, SceneParserRefusesMutantsCleanly) {
  std::ifstream in(std::string(DFB_SOURCE_DIR) + "/scenes/demo.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string seed = buf.str();
  ASSERT_FALSE(seed.empty());
  std::mt19937_64 rng(42);
  int accepted = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string text = mutate(seed, rng);
    try {
      auto scene = scene::Scene::from_text(text, "mutant.yaml");
      // A scene that validates can be read without surprises.
      (void)scene.root().section("run").number("duration");
      for (const auto& g : scene.root().section("grains").list("list")) (void)g.vec3("position");
      ++accepted;
    } catch (const SceneError&) {
      ++refused;
    }
  }
  EXPECT_GT(accepted, 10);
  EXPECT_GT(refused, 100);
}

}  // namespace
