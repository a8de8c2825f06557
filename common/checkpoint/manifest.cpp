#include "common/checkpoint/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/io/state_file.hpp"

namespace dfb::checkpoint {
namespace fs = std::filesystem;

std::string checkpoint_folder(const std::string& run_dir, std::uint64_t window) {
  return fmt::format("{}/checkpoints/w{:012d}", run_dir, window);
}

void write_manifest(const std::string& folder, Manifest m, const std::vector<std::string>& files) {
  nlohmann::json j = {{"schema", m.schema},
                      {"window", m.window},
                      {"run_id", m.run_id},
                      {"scene_sha256", m.scene_sha256},
                      {"programs", m.programs}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files)
    list.push_back({{"path", f}, {"sha256", io::sha256_file(folder + "/" + f)}});
  j["files"] = list;
  const std::string tmp = folder + "/manifest.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write (disk full?)", tmp));
  }
  fs::rename(tmp, folder + "/manifest.json");
}

std::string check_checkpoint(const std::string& folder, Manifest& m) {
  const std::string path = folder + "/manifest.json";
  std::ifstream in(path);
  if (!in) return path + ": missing (an unfinished checkpoint?)";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    m.schema = j.at("schema").get<int>();
    if (m.schema != kCheckpointSchema)
      return fmt::format("{}: checkpoint schema {}, this build reads {}", path, m.schema,
                         kCheckpointSchema);
    m.window = j.at("window").get<std::uint64_t>();
    m.run_id = j.at("run_id").get<std::string>();
    m.scene_sha256 = j.at("scene_sha256").get<std::string>();
    m.programs = j.at("programs").get<std::map<std::string, std::string>>();
    m.files.clear();
    for (const auto& f : j.at("files"))
      m.files.push_back({f.at("path").get<std::string>(), f.at("sha256").get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    return fmt::format("{}: unreadable manifest: {}", path, e.what());
  }
  for (const auto& f : m.files) {
    const std::string file = folder + "/" + f.path;
    std::string sum;
    try {
      sum = io::sha256_file(file);
    } catch (const std::runtime_error&) {
      return file + ": missing";
    }
    if (sum != f.sha256)
      return fmt::format("{}: checksum {} differs from the manifest's {} (corrupted)", file,
                         sum.substr(0, 12), f.sha256.substr(0, 12));
  }
  return {};
}

std::vector<std::string> checkpoint_folders(const std::string& run_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(run_dir + "/checkpoints", ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.size() == 13 && name[0] == 'w') out.push_back(e.path().string());
  }
  std::sort(out.rbegin(), out.rend());  // zero-padded names: lexical order is window order
  return out;
}

void prune_checkpoints(const std::string& run_dir, std::size_t keep) {
  auto folders = checkpoint_folders(run_dir);
  for (std::size_t i = keep; i < folders.size(); ++i) fs::remove_all(folders[i]);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(run_dir + "/checkpoints", ec))
    if (e.path().extension() == ".tmp" || e.path().extension() == ".stale")
      fs::remove_all(e.path());
}

}  // namespace dfb::checkpoint
