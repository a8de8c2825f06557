// The checkpoint folders and manifests (common/checkpoint/manifest.hpp), as the orchestrator
// names them.
#pragma once

#include "common/checkpoint/manifest.hpp"

namespace dfb::orchestrator {
using checkpoint::check_checkpoint;
using checkpoint::checkpoint_folder;
using checkpoint::checkpoint_folders;
using checkpoint::Manifest;
using checkpoint::ManifestFile;
using checkpoint::prune_checkpoints;
using checkpoint::write_manifest;
}  // namespace dfb::orchestrator
