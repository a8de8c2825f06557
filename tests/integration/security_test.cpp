// Security of a run: the ipc socket lives in a directory only the user can open; tcp endpoints
// admit only the run's CurveZMQ client key; other peers are refused and logged.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <thread>
#include <zmq.hpp>

#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;
using ::testing::HasSubstr;

int mode_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mode & 0777;
}

std::string tcp_scene(const std::string& dir, const std::string& duration) {
  return scene_variant("lifecycle_dem_shell.yaml", dir + "/s.yaml",
                       {{"fault: none", "velocity: 0.0"},
                        {"timeout: 20", "timeout: 20\n  endpoint: tcp://127.0.0.1:0"},
                        {"duration: 0.5", "duration: " + duration}});
}

TEST(Security, IpcRunDirectoryIsPrivate) {
  std::string out = fresh_dir("ipc-mode");
  ASSERT_EQ(orchestrate(scene_path("lifecycle_grains_only.yaml"), out), 0);
  EXPECT_EQ(mode_of(out), 0700);
}

TEST(Security, TcpRunIsAuthenticatedAndCompletes) {
  std::string dir = fresh_dir("tcp");
  ASSERT_EQ(orchestrate(tcp_scene(dir, "0.5"), dir + "/out"), 0) << read_file(dir + "/out.log");
  EXPECT_EQ(mode_of(dir + "/out/keys/client.key"), 0600);
  EXPECT_EQ(mode_of(dir + "/out/keys"), 0700);
  EXPECT_THAT(read_file(dir + "/out.log"), HasSubstr("(CurveZMQ; client keys in"));
}

TEST(Security, PeerWithoutTheRunsKeyIsRefusedAndLogged) {
  std::string dir = fresh_dir("tcp-intruder");
  auto proc =
      start({bin("orchestrator"), "run", tcp_scene(dir, "4.0"), "--out", dir + "/out", "--quiet"},
            dir + "/log");
  std::string endpoint;
  for (int i = 0; i < 500 && endpoint.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::string log = read_file(dir + "/log");
    auto at = log.find("listening on ");
    if (at != std::string::npos) endpoint = log.substr(at + 13, log.find(' ', at + 13) - at - 13);
  }
  ASSERT_FALSE(endpoint.empty()) << read_file(dir + "/log");
  std::string server_public = read_file(dir + "/out/keys/client.key").substr(0, 40);

  zmq::context_t ctx;
  // Knows the server's public key, but not the run's client key.
  zmq::socket_t forger(ctx, zmq::socket_type::dealer);
  char pub[41], sec[41];
  zmq_curve_keypair(pub, sec);
  forger.set(zmq::sockopt::curve_serverkey, server_public);
  forger.set(zmq::sockopt::curve_publickey, std::string(pub));
  forger.set(zmq::sockopt::curve_secretkey, std::string(sec));
  forger.set(zmq::sockopt::routing_id, "dem");  // even pretending to be a solver
  forger.set(zmq::sockopt::linger, 0);
  forger.connect(endpoint);
  forger.send(zmq::str_buffer("x"), zmq::send_flags::dontwait);
  // Speaks no security at all.
  zmq::socket_t plain(ctx, zmq::socket_type::dealer);
  plain.set(zmq::sockopt::routing_id, "plain");
  plain.set(zmq::sockopt::linger, 0);
  plain.connect(endpoint);
  plain.send(zmq::str_buffer("garbage"), zmq::send_flags::dontwait);

  EXPECT_EQ(proc.wait(), 0) << read_file(dir + "/log");
  const std::string log = read_file(dir + "/log");
  EXPECT_THAT(log, HasSubstr("refused an unauthenticated peer from 127.0.0.1 (mechanism CURVE, "
                             "unknown client key)"));
  EXPECT_THAT(log, ::testing::Not(HasSubstr("from 'plain'")));  // never got in
}

}  // namespace
