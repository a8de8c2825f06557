#include "common/trace/trace.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <cstring>
#include <stdexcept>

namespace dfb::trace {
namespace {
constexpr char kPlain[] = "DFBTRACE1\n";
constexpr char kCompressed[] = "DFBTRACEZ\n";
constexpr std::size_t kMagicSize = sizeof kPlain - 1;
static_assert(sizeof kCompressed == sizeof kPlain);
constexpr std::uint8_t kFromSolver = 1, kDeflated = 2;

// Raw deflate (no zlib header: 6 bytes less per record), default level.
std::string deflate_bytes(const void* data, std::size_t size) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib: cannot start deflate");
  std::string out(deflateBound(&z, static_cast<uLong>(size)), '\0');
  z.next_in = static_cast<Bytef*>(const_cast<void*>(data));
  z.avail_in = static_cast<uInt>(size);
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib: deflate failed");
  return out;
}

bool inflate_bytes(const std::string& in, std::string& out, std::size_t length) {
  z_stream z{};
  if (inflateInit2(&z, -15) != Z_OK) return false;
  out.assign(length, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = inflate(&z, Z_FINISH);
  const bool ok = rc == Z_STREAM_END && z.total_out == length;
  inflateEnd(&z);
  return ok;
}
}  // namespace

Writer::Writer(const std::string& path, bool compress)
    : file_(std::fopen(path.c_str(), "wb")), path_(path), compress_(compress) {
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot create the trace", path));
  put(compress ? kCompressed : kPlain, kMagicSize);
}

Writer::~Writer() {
  if (file_) std::fclose(file_);
}

void Writer::put(const void* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size)
    throw std::runtime_error(fmt::format("{}: cannot write the trace (disk full?)", path_));
  bytes_ += size;
}

void Writer::write(Direction d, std::uint64_t window, const void* data, std::size_t size) {
  const auto len = static_cast<std::uint32_t>(size);
  raw_bytes_ += size;
  if (!compress_) {
    const auto dir = static_cast<std::uint8_t>(d);
    put(&dir, 1);
    put(&window, 8);
    put(&len, 4);
    put(data, size);
    return;
  }
  buffer_ = deflate_bytes(data, size);
  const bool deflated = buffer_.size() < size;
  std::uint8_t flags = (d == Direction::from_solver ? kFromSolver : 0) | (deflated ? kDeflated : 0);
  const auto stored = static_cast<std::uint32_t>(deflated ? buffer_.size() : size);
  put(&flags, 1);
  put(&window, 8);
  put(&stored, 4);
  put(&len, 4);
  put(deflated ? buffer_.data() : data, stored);
}

Reader::Reader(const std::string& path) : file_(std::fopen(path.c_str(), "rb")), path_(path) {
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot open the trace", path));
  char magic[kMagicSize];
  const bool read_ok = std::fread(magic, 1, kMagicSize, file_) == kMagicSize;
  compressed_ = read_ok && std::memcmp(magic, kCompressed, kMagicSize) == 0;
  if (!read_ok || (!compressed_ && std::memcmp(magic, kPlain, kMagicSize) != 0)) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error(
        fmt::format("{}: not a trace of this program (bad header; expected a file written by "
                    "orchestrator run --record)",
                    path));
  }
}

Reader::~Reader() {
  if (file_) std::fclose(file_);
}

bool Reader::header(Header& h) {
  h.offset = std::ftell(file_);
  if (std::fread(&h.flags, 1, 1, file_) != 1) return false;
  bool ok = std::fread(&h.window, 8, 1, file_) == 1 && std::fread(&h.stored, 4, 1, file_) == 1;
  if (compressed_)
    ok = ok && std::fread(&h.length, 4, 1, file_) == 1 && h.flags <= (kFromSolver | kDeflated);
  else
    ok = ok && h.flags <= kFromSolver;
  if (!ok) throw std::runtime_error(fmt::format("{}: damaged record at byte {}", path_, h.offset));
  if (!compressed_) h.length = h.stored;
  return true;
}

bool Reader::next(Record& r) {
  Header h;
  if (!header(h)) return false;
  r.direction = (h.flags & kFromSolver) ? Direction::from_solver : Direction::to_solver;
  r.window = h.window;
  std::string stored(h.stored, '\0');
  if (h.stored > 0 && std::fread(stored.data(), 1, h.stored, file_) != h.stored)
    throw std::runtime_error(fmt::format("{}: record at byte {} is cut short", path_, h.offset));
  if (!(h.flags & kDeflated)) {
    r.bytes = std::move(stored);
  } else if (!inflate_bytes(stored, r.bytes, h.length)) {
    throw std::runtime_error(
        fmt::format("{}: record at byte {} does not inflate to its {} bytes (damaged)", path_,
                    h.offset, h.length));
  }
  return true;
}

bool Reader::skip_to_window(std::uint64_t window) {
  Header h;
  while (header(h)) {
    if (h.window >= window) {
      std::fseek(file_, h.offset, SEEK_SET);
      return true;
    }
    if (std::fseek(file_, h.stored, SEEK_CUR) != 0)
      throw std::runtime_error(fmt::format("{}: record at byte {} is cut short", path_, h.offset));
  }
  return false;
}

std::vector<Record> read(const std::string& path) {
  Reader reader(path);
  std::vector<Record> out;
  for (Record r; reader.next(r);) out.push_back(std::move(r));
  return out;
}

}  // namespace dfb::trace
