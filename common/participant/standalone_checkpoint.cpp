#include "common/participant/standalone_checkpoint.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/log/log.hpp"
#include "common/participant/solver.hpp"

namespace dfb::participant {
namespace fs = std::filesystem;

void write_run_file(const std::string& dir, const StandaloneRun& run) {
  nlohmann::json j = {{"mode", "standalone"},
                      {"program", run.program},
                      {"run_id", run.run_id},
                      {"scene", fs::absolute(run.scene_file).string()},
                      {"scene_sha256", run.scene_sha256}};
  if (run.checkpoint_every >= 0) j["checkpoint_every"] = run.checkpoint_every;
  if (run.checkpoint_wall >= 0) j["checkpoint_wall"] = run.checkpoint_wall;
  std::ofstream out(dir + "/run.json");
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(dir + "/run.json: cannot write (disk full?)");
}

StandaloneRun read_run_file(const std::string& dir) {
  const std::string path = dir + "/run.json";
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(fmt::format(
        "{}: missing; is {} the output folder of a standalone run (--out)?", path, dir));
  StandaloneRun run;
  try {
    auto j = nlohmann::json::parse(in);
    if (j.value("mode", "") != "standalone")
      throw std::runtime_error(fmt::format(
          "{}: not a standalone run (resume a coupled run with: orchestrator resume {})", path,
          dir));
    run.program = j.at("program").get<std::string>();
    run.run_id = j.at("run_id").get<std::string>();
    run.scene_file = j.at("scene").get<std::string>();
    run.scene_sha256 = j.at("scene_sha256").get<std::string>();
    run.checkpoint_every = j.value("checkpoint_every", -1L);
    run.checkpoint_wall = j.value("checkpoint_wall", -1.0);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: unreadable: {}", path, e.what()));
  }
  return run;
}

void take_standalone_checkpoint(Solver& solver, const std::string& role, const StandaloneRun& run,
                                const std::string& dir, std::uint64_t window, const io::State& own,
                                std::size_t keep) {
  const std::string final_dir = checkpoint::checkpoint_folder(dir, window);
  const std::string tmp = final_dir + ".tmp";
  try {
    fs::remove_all(tmp);
    fs::create_directories(tmp + "/" + role);
    std::vector<std::string> files;
    for (const auto& f : solver.write_checkpoint(fs::absolute(tmp + "/" + role).string()))
      files.push_back(role + "/" + f);
    io::write_state(tmp + "/standalone.h5", own);
    files.push_back("standalone.h5");
    checkpoint::Manifest m;
    m.window = window;
    m.run_id = run.run_id;
    m.scene_sha256 = run.scene_sha256;
    m.programs[role] = solver.program() + " " + solver.version();
    checkpoint::write_manifest(tmp, m, files);
    if (fs::exists(final_dir)) {  // one refused at resume: replaced
      fs::rename(final_dir, final_dir + ".stale");
      fs::remove_all(final_dir + ".stale");
    }
    fs::rename(tmp, final_dir);
    checkpoint::prune_checkpoints(dir, keep);
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("checkpoint of window {} failed: {}; the previous checkpoints are intact",
                    window, e.what()));
  }
  log::info(fmt::format("checkpoint of window {} in {}", window, final_dir));
}

ResumePoint pick_standalone_checkpoint(const std::string& dir, const StandaloneRun& run,
                                       const std::string& role,
                                       const std::string& program_version) {
  const auto folders = checkpoint::checkpoint_folders(dir);
  for (const auto& folder : folders) {
    ResumePoint p;
    p.folder = folder;
    std::string problem = checkpoint::check_checkpoint(folder, p.manifest);
    if (problem.empty() && p.manifest.scene_sha256 != run.scene_sha256)
      problem = fmt::format("{}: taken with another scene (the scene file {} changed since)",
                            folder, run.scene_file);
    if (problem.empty() && p.manifest.programs[role] != program_version)
      problem = fmt::format("{}: written by {}, this is {}; resume with the same program", folder,
                            p.manifest.programs[role], program_version);
    if (problem.empty()) {
      try {
        p.own = io::read_state(folder + "/standalone.h5");
      } catch (const std::exception& e) {
        problem = e.what();
      }
    }
    if (!problem.empty()) {
      log::warn("refused checkpoint " + problem);
      continue;
    }
    log::info(fmt::format("resuming from {} (window {})", folder, p.manifest.window));
    return p;
  }
  throw std::runtime_error(fmt::format("{}: no complete, valid checkpoint to resume from{}", dir,
                                       folders.empty()
                                           ? " (none was written: see run.checkpoint_every or "
                                             "--checkpoint-every)"
                                           : ""));
}

void restore_standalone(Solver& solver, const std::string& role, const ResumePoint& point) {
  std::vector<std::string> files;
  for (const auto& f : point.manifest.files)
    if (f.path.starts_with(role + "/")) files.push_back(f.path.substr(role.size() + 1));
  solver.read_checkpoint(fs::absolute(point.folder + "/" + role).string(), files);
}

}  // namespace dfb::participant
