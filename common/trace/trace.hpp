// Traces of a run: every message that crosses the orchestrator, per solver, in order, so one
// solver can be replayed alone (`<solver> replay TRACE`) or played back in a live run
// (the replay_solver substitute). File RUN_DIR/trace/<role>.trace:
//   "DFBTRACE1\n", then records: u8 direction (0: to the solver, 1: from it), u64 window,
//   u32 length, `length` bytes of a serialized Envelope (little-endian integers).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dfb::trace {

enum class Direction : std::uint8_t { to_solver = 0, from_solver = 1 };

struct Record {
  Direction direction;
  std::uint64_t window;
  std::string bytes;
};

class Writer {
 public:
  explicit Writer(const std::string& path);  // throws std::runtime_error naming the file
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void write(Direction d, std::uint64_t window, const void* data, std::size_t size);
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  std::FILE* file_;
  std::string path_;
  std::uint64_t bytes_ = 0;
};

// Reads a whole trace; throws std::runtime_error naming the file and the offset of a damaged
// record.
std::vector<Record> read(const std::string& path);

}  // namespace dfb::trace
