// A solver's or the orchestrator's state as one HDF5 file of named 1-D datasets (float64,
// uint64 or raw bytes) plus string attributes on the root. Written to a temporary name and
// renamed, without timestamps, so the same state gives the same bytes. Readable with h5py.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dfb::io {

struct State {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::uint64_t>> integers;
  std::map<std::string, std::string> bytes;       // opaque blobs (e.g. serialized messages)
  std::map<std::string, std::string> attributes;  // short texts: schema, program, version
};

// Throws std::runtime_error naming the file on failure (e.g. a full disk).
void write_state(const std::string& path, const State& state);
// Throws std::runtime_error naming the file and dataset when it is missing or unreadable.
State read_state(const std::string& path);

// Hex SHA-256 of a file's bytes; throws std::runtime_error if it cannot be read.
std::string sha256_file(const std::string& path);
std::string sha256_text(const std::string& text);

}  // namespace dfb::io
