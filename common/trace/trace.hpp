// Traces of a run: every message that crosses the orchestrator, per solver, in order, so one
// solver can be replayed alone (`<solver> replay TRACE`) or played back in a live run
// (the replay_solver substitute). File RUN_DIR/trace/<role>.trace, little-endian integers:
//   plain:      "DFBTRACE1\n", then records: u8 direction (0: to the solver, 1: from it),
//               u64 window, u32 length, `length` bytes of a serialized Envelope;
//   compressed: "DFBTRACEZ\n", then records: u8 flags (bit 0: direction, bit 1: deflated),
//               u64 window, u32 stored length, u32 message length, `stored length` bytes: the
//               Envelope, raw deflate (zlib) when bit 1 is set, as is otherwise (a record that
//               does not shrink is stored as is).
// Every record is compressed on its own, so a reader finds the records of a window from the
// headers alone, without inflating the ones before (Reader::skip_to_window).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace dfb::trace {

enum class Direction : std::uint8_t { to_solver = 0, from_solver = 1 };

struct Record {
  Direction direction;
  std::uint64_t window;
  std::string bytes;  // the serialized Envelope (inflated)
};

class Writer {
 public:
  // Throws std::runtime_error naming the file. `compress`: deflate each record.
  explicit Writer(const std::string& path, bool compress = false);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void write(Direction d, std::uint64_t window, const void* data, std::size_t size);
  std::uint64_t bytes_written() const { return bytes_; }      // the file's size so far
  std::uint64_t message_bytes() const { return raw_bytes_; }  // the messages' own bytes

 private:
  void put(const void* data, std::size_t size);
  std::FILE* file_;
  std::string path_;
  bool compress_;
  std::uint64_t bytes_ = 0, raw_bytes_ = 0;
  std::string buffer_;
};

// Reads a trace of either form, one record at a time. Errors (std::runtime_error) name the
// file and the byte offset of a damaged record.
class Reader {
 public:
  explicit Reader(const std::string& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  bool compressed() const { return compressed_; }
  // The next record; false at the end of the file.
  bool next(Record& out);
  // Moves to the first record of window >= `window`, reading only the headers of the records
  // before it; false if there is none.
  bool skip_to_window(std::uint64_t window);

 private:
  struct Header {
    std::uint8_t flags = 0;
    std::uint64_t window = 0;
    std::uint32_t stored = 0, length = 0;
    long offset = 0;
  };
  bool header(Header& h);
  std::FILE* file_;
  std::string path_;
  bool compressed_ = false;
};

// Reads a whole trace of either form; throws std::runtime_error as Reader does.
std::vector<Record> read(const std::string& path);

}  // namespace dfb::trace
