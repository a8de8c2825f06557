// tools/remote_solver, the launcher of a solver on another host in a tcp:// run: the remote
// shell (ssh) is replaced by a stand-in that runs the command here, so the test checks what the
// launcher does: the key file copied (and removed after), the wildcard listening address
// replaced by a reachable one, the solver admitted with the run's CurveZMQ keys, and the run
// equal to one over ipc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>

#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class RemoteSolver : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("remote");
    // ssh HOST COMMAND: runs COMMAND with a shell, as sshd would on HOST.
    const std::string ssh = dir_ + "/fake_ssh";
    std::ofstream(ssh)
        << "#!/bin/sh\necho \"fake_ssh: on $1\" >&2\nshift\nexec /bin/sh -c \"$*\"\n";
    ::chmod(ssh.c_str(), 0755);
    ::setenv("DFB_SSH", ssh.c_str(), 1);
    ::setenv("DFB_REMOTE_KEY_DIR", (dir_ + "/remote-keys").c_str(), 1);
    ::setenv("DFB_ORCHESTRATOR_HOST", "127.0.0.1", 1);
  }
  void TearDown() override {
    for (const char* v : {"DFB_SSH", "DFB_REMOTE_KEY_DIR", "DFB_ORCHESTRATOR_HOST"}) ::unsetenv(v);
  }
  std::string scene(const std::string& endpoint, const std::string& name) {
    const std::string launcher =
        std::string(DFB_TOOLS_DIR) + "/remote_solver gpu-host " + bin("coupled_mass");
    return scene_variant(
        "lifecycle_dem_shell.yaml", dir_ + "/" + name,
        {{"fault: none", "velocity: 0.0"},
         {"timeout: 20", "timeout: 20\n  endpoint: " + endpoint},
         {"  dem:\n    command: coupled_mass", "  dem:\n    command: " + launcher}});
  }
  std::string dir_;
};

TEST_F(RemoteSolver, RunsTheSolverThroughTheRemoteShellWithTheRunsKeys) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(orchestrate(scene("tcp://0.0.0.0:0", "remote.yaml"), out), 0)
      << read_file(out + ".log") << read_file(out + "/dem.log");
  const std::string log = read_file(out + "/dem.log");
  EXPECT_THAT(log, HasSubstr("fake_ssh: on gpu-host"));
  EXPECT_THAT(log, HasSubstr("connect --endpoint tcp://127.0.0.1:"));  // not 0.0.0.0
  EXPECT_THAT(log, HasSubstr("--keys " + dir_ + "/remote-keys/"));
  EXPECT_TRUE(fs::is_empty(dir_ + "/remote-keys")) << "the copied key file is left behind";
  // The same run over ipc, all local, gives the same figures.
  const std::string local = dir_ + "/local";
  ASSERT_EQ(orchestrate(scene_variant("lifecycle_dem_shell.yaml", dir_ + "/local.yaml",
                                      {{"fault: none", "velocity: 0.0"}}),
                        local),
            0);
  EXPECT_EQ(report(out)["final_figures"], report(local)["final_figures"]);
}

TEST_F(RemoteSolver, RefusesAnIpcRunWithTheFix) {
  const std::string out = dir_ + "/ipc";
  EXPECT_EQ(orchestrate(scene("ipc", "ipc.yaml"), out), 1);
  EXPECT_THAT(read_file(out + "/dem.log"), HasSubstr("endpoint 'ipc://"));
  EXPECT_THAT(read_file(out + "/dem.log"),
              HasSubstr("is not tcp://; set solvers.endpoint: tcp://0.0.0.0:PORT in the scene"));
}

}  // namespace
