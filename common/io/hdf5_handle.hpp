// Internal to dfb_io: an owning HDF5 identifier, closed when it goes out of scope, so that an
// exception thrown half-way through writing a file leaks no handle.
#pragma once

#include <hdf5.h>

#include <utility>

namespace dfb::io {

class H5Handle {
 public:
  using Close = herr_t (*)(hid_t);
  H5Handle(hid_t id, Close closer) : id_(id), close_(closer) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now and reports the result: closing a file is where HDF5 flushes, so a full disk
  // shows up here.
  bool close() { return id_ < 0 || close_(std::exchange(id_, -1)) >= 0; }

 private:
  hid_t id_;
  Close close_;
};

}  // namespace dfb::io
