#include "common/io/state_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>
#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dfb::io {
namespace {

constexpr const char* kReal = "real:";
constexpr const char* kInt = "int:";
constexpr const char* kBytes = "bytes:";

// HDF5 reads '/' in a name as a group path; keys may contain it, so it is escaped.
std::string escape(const std::string& key) {
  std::string out;
  for (char c : key)
    out += c == '/' ? std::string("%2F") : c == '%' ? std::string("%25") : std::string(1, c);
  return out;
}

std::string unescape(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '%' && i + 2 < name.size()) {
      out += name.substr(i + 1, 2) == "2F" ? '/' : '%';
      i += 2;
    } else {
      out += name[i];
    }
  }
  return out;
}

struct Writer {
  hid_t file;
  hid_t dcpl;
  const std::string& path;

  void dataset(const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
               hsize_t n) {
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t set = H5Dcreate2(file, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    bool ok =
        set >= 0 && (n == 0 || H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    if (!ok) throw std::runtime_error(fmt::format("{}: cannot write dataset {}", path, name));
  }

  void attribute(const std::string& name, const std::string& value) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<std::size_t>(1, value.size()));
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    bool ok = attr >= 0 && H5Awrite(attr, type, value.empty() ? "" : value.c_str()) >= 0;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    if (!ok) throw std::runtime_error(fmt::format("{}: cannot write attribute {}", path, name));
  }
};

}  // namespace

void write_state(const std::string& path, const State& state) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp";
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file < 0) throw std::runtime_error(fmt::format("{}: cannot create the file", tmp));
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, false);  // same state, same bytes
  Writer w{file, dcpl, tmp};
  try {
    for (const auto& [k, v] : state.reals)
      w.dataset(kReal + escape(k), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size());
    for (const auto& [k, v] : state.integers)
      w.dataset(kInt + escape(k), H5T_STD_U64LE, H5T_NATIVE_UINT64, v.data(), v.size());
    for (const auto& [k, v] : state.bytes)
      w.dataset(kBytes + escape(k), H5T_STD_U8LE, H5T_NATIVE_UINT8, v.data(), v.size());
    for (const auto& [k, v] : state.attributes) w.attribute(k, v);
  } catch (...) {
    H5Pclose(dcpl);
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  H5Pclose(dcpl);
  if (H5Fclose(file) < 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot finish writing (disk full?)", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("cannot rename {} to {}", tmp, path));
}

namespace {

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

template <class T>
std::vector<T> read_array(hid_t file, const std::string& name, hid_t mem_type,
                          const std::string& path) {
  hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(fmt::format("{}: cannot open dataset {}", path, name));
  hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<T> out(n);
  bool ok = n == 0 || H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
  H5Sclose(space);
  H5Dclose(set);
  if (!ok) throw std::runtime_error(fmt::format("{}: cannot read dataset {}", path, name));
  return out;
}

}  // namespace

State read_state(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(fmt::format("{}: not a readable HDF5 file", path));
  State s;
  try {
    std::vector<std::string> names, attrs;
    H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names);
    for (const auto& n : names) {
      if (n.starts_with(kReal))
        s.reals[unescape(n.substr(5))] = read_array<double>(file, n, H5T_NATIVE_DOUBLE, path);
      else if (n.starts_with(kInt))
        s.integers[unescape(n.substr(4))] =
            read_array<std::uint64_t>(file, n, H5T_NATIVE_UINT64, path);
      else if (n.starts_with(kBytes)) {
        auto v = read_array<std::uint8_t>(file, n, H5T_NATIVE_UINT8, path);
        s.bytes[unescape(n.substr(6))] = std::string(v.begin(), v.end());
      }
    }
    hsize_t idx = 0;
    H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &attrs);
    for (const auto& a : attrs) {
      hid_t attr = H5Aopen(file, a.c_str(), H5P_DEFAULT);
      hid_t type = H5Aget_type(attr);
      std::string value(H5Tget_size(type), '\0');
      H5Aread(attr, type, value.data());
      while (!value.empty() && value.back() == '\0') value.pop_back();
      s.attributes[a] = value;
      H5Tclose(type);
      H5Aclose(attr);
    }
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  return s;
}

namespace {
std::string digest(EVP_MD_CTX* ctx) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx, md, &n);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  for (unsigned int i = 0; i < n; ++i) hex += fmt::format("{:02x}", md[i]);
  return hex;
}
}  // namespace

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", path));
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    EVP_DigestUpdate(ctx, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return digest(ctx);
}

std::string sha256_text(const std::string& text) {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  EVP_DigestUpdate(ctx, text.data(), text.size());
  return digest(ctx);
}

}  // namespace dfb::io
