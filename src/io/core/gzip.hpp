// gzip (RFC 1952) through zlib: recognising, inflating a whole file and deflating an output stream.
#pragma once

#include <zlib.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "io/core/huge_pages.hpp"

namespace brink::io {

class AtomicFile;

// True when `bytes` start with the gzip magic 1f 8b.
bool is_gzip(std::string_view bytes);

// Inflated bytes, in a buffer that only the written part of occupies memory, with a NUL after them.
class Inflated {
 public:
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  friend Inflated gunzip(const std::filesystem::path& path, std::string_view bytes, std::size_t head_bytes,
                         const std::function<void(std::string_view)>& check_head);
  HugeBuffer data_;
  std::size_t size_ = 0;
};

// The inflated contents of every gzip member in `bytes`, one after another (as gunzip writes them).
// Throws InputError naming `path` and the compressed byte offset for a damaged or truncated stream,
// and when the inflated size would exceed this machine's memory. With `check_head`, the first
// `head_bytes` inflated bytes are handed to it before any more is inflated (a format's magic: a
// bomb of zeros fails there, not after its whole size); a stream shorter than that is not checked.
Inflated gunzip(const std::filesystem::path& path, std::string_view bytes, std::size_t head_bytes = 0,
                const std::function<void(std::string_view)>& check_head = {});

// Compresses appended bytes into `out` as one gzip member; finish() writes the trailer.
class GzipWriter {
 public:
  explicit GzipWriter(AtomicFile& out);
  ~GzipWriter();
  GzipWriter(const GzipWriter&) = delete;
  GzipWriter& operator=(const GzipWriter&) = delete;

  void append(const void* data, std::size_t size);
  void finish();

 private:
  void pump(int flush);

  AtomicFile& out_;
  z_stream stream_{};
  std::string buffer_;
};

}  // namespace brink::io
