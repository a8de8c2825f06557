// Checkpoints on disk, shared by the orchestrator and the standalone mode. A checkpoint of
// window boundary W is the folder RUN_DIR/checkpoints/wNNNNNNNNNNNN holding each solver's files
// (in a subfolder per role), the driver's own state (orchestrator.h5, or standalone.h5 in a
// standalone run) and manifest.json naming every file with its SHA-256. It is assembled under the
// name "....tmp" and renamed when complete, so a crash mid-write leaves the previous checkpoints
// untouched and is never mistaken for a complete one.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dfb::checkpoint {

inline constexpr int kCheckpointSchema = 1;

struct ManifestFile {
  std::string path;  // relative to the checkpoint folder
  std::string sha256;
};

struct Manifest {
  int schema = kCheckpointSchema;
  std::uint64_t window = 0;  // windows completed when it was taken
  std::string run_id, scene_sha256;
  std::map<std::string, std::string> programs;  // role -> "program version"
  std::vector<ManifestFile> files;
};

std::string checkpoint_folder(const std::string& run_dir, std::uint64_t window);
// Computes the checksums of `files` (relative to `folder`), writes manifest.json.
void write_manifest(const std::string& folder, Manifest manifest,
                    const std::vector<std::string>& files);
// "" when the folder's manifest parses, has this schema, and every file matches its checksum;
// else what is wrong, naming the file.
std::string check_checkpoint(const std::string& folder, Manifest& manifest_out);
// Complete checkpoint folders of a run, newest first.
std::vector<std::string> checkpoint_folders(const std::string& run_dir);
// Removes all but the newest `keep` complete checkpoints, and any unfinished ".tmp" folder.
void prune_checkpoints(const std::string& run_dir, std::size_t keep);

}  // namespace dfb::checkpoint
