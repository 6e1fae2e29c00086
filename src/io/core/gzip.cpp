#include "io/core/gzip.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "io/core/atomic_file.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

// zlib counts in uInt; larger spans are fed in pieces of this size.
constexpr std::size_t kMostPerCall = std::size_t{1} << 30;

double physical_memory() {
  return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

// Frees zlib's inflate state on every exit path.
struct Inflater {
  z_stream stream{};
  Inflater() {
    // 16 + MAX_WBITS: a gzip header and trailer, not a bare zlib stream.
    if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) throw std::bad_alloc();
  }
  ~Inflater() { inflateEnd(&stream); }
};

}  // namespace

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

Inflated gunzip(const std::filesystem::path& path, std::string_view bytes, std::size_t head_bytes,
                const std::function<void(std::string_view)>& check_head) {
  Inflater inflater;
  z_stream& z = inflater.stream;
  // The first guess is the size the (last) member's trailer gives, bounded by deflate's best ratio
  // (about 1032:1), so a forged trailer cannot make it huge; the buffer doubles when it is too small.
  // Pages of the buffer not yet written cost no memory.
  constexpr double kMostCompression = 1100.0;
  std::size_t capacity = 65536;
  bool head_checked = !check_head || head_bytes == 0;
  if (bytes.size() >= 18) {
    std::uint32_t trailer = 0;
    for (int b = 0; b < 4; ++b)
      trailer |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[bytes.size() - 4 + b]))
                 << (8 * b);
    const double bound = kMostCompression * static_cast<double>(bytes.size()) + 65536.0;
    capacity =
        std::max<std::size_t>(capacity, static_cast<std::size_t>(std::min<double>(trailer, bound)) + 1);
  }
  Inflated out;
  out.data_ = allocate_huge(capacity);
  std::size_t produced = 0;
  std::size_t consumed = 0;
  const double memory = physical_memory();
  while (true) {
    const std::size_t in_left = bytes.size() - consumed;
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + consumed));
    z.avail_in = static_cast<uInt>(std::min(in_left, kMostPerCall));
    if (produced == capacity) {
      if (memory > 0 && 2.0 * static_cast<double>(capacity) > memory)
        throw_input(path, "gzip stream: inflates to more than this machine's memory ({} bytes)", memory);
      HugeBuffer larger = allocate_huge(2 * capacity);
      std::memcpy(larger.get(), out.data_.get(), produced);
      out.data_ = std::move(larger);
      capacity *= 2;
    }
    // Until the head is checked, inflate no further than it (the buffer is still the first 64 KiB).
    const std::size_t out_left = head_checked ? capacity - produced : head_bytes - produced;
    z.next_out = reinterpret_cast<Bytef*>(out.data_.get() + produced);
    z.avail_out = static_cast<uInt>(std::min(out_left, kMostPerCall));
    const uInt avail_in = z.avail_in;
    const uInt avail_out = z.avail_out;
    const int status = inflate(&z, Z_NO_FLUSH);
    consumed += avail_in - z.avail_in;
    produced += avail_out - z.avail_out;
    if (!head_checked && produced == head_bytes) {
      check_head(std::string_view(out.data_.get(), produced));
      head_checked = true;
    }
    if (status == Z_STREAM_END) {
      // Another member may follow (cat a.gz b.gz); anything else after the first is an error.
      if (consumed == bytes.size()) break;
      if (!is_gzip(bytes.substr(consumed)))
        throw_input(path, "gzip stream: compressed byte {}: data after the end of the stream", consumed);
      inflateReset(&z);
      continue;
    }
    if (status == Z_DATA_ERROR || status == Z_NEED_DICT)
      throw_input(path, "gzip stream: compressed byte {}: {}", consumed,
                  z.msg != nullptr ? z.msg : "damaged");
    if (status == Z_MEM_ERROR) throw std::bad_alloc();
    if (status == Z_BUF_ERROR && consumed == bytes.size() && z.avail_out > 0)
      throw_input(path, "gzip stream: ends early at compressed byte {} (truncated file)", consumed);
  }
  // One NUL past the end, as FileBytes leaves one: the text parsers may look one byte beyond.
  if (produced == capacity) {
    HugeBuffer larger = allocate_huge(capacity + 1);
    std::memcpy(larger.get(), out.data_.get(), produced);
    out.data_ = std::move(larger);
  }
  out.data_[produced] = '\0';
  out.size_ = produced;
  return out;
}

GzipWriter::GzipWriter(AtomicFile& out) : out_(out) {
  // Level 1: particle floats shrink little more at zlib's default level 6 (30.2 against 30.4 MB for a
  // 1M-particle BGEO), which took 9.8 s to write against 3.4 s here (same, loaded, machine).
  if (deflateInit2(&stream_, Z_BEST_SPEED, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::bad_alloc();
  buffer_.resize(std::size_t{1} << 18);
}

GzipWriter::~GzipWriter() {
  deflateEnd(&stream_);
}

void GzipWriter::pump(int flush) {
  int status = Z_OK;
  do {
    stream_.next_out = reinterpret_cast<Bytef*>(buffer_.data());
    stream_.avail_out = static_cast<uInt>(buffer_.size());
    status = deflate(&stream_, flush);
    out_.append(buffer_.data(), buffer_.size() - stream_.avail_out);
  } while (stream_.avail_out == 0 || (flush == Z_FINISH && status != Z_STREAM_END));
}

void GzipWriter::append(const void* data, std::size_t size) {
  const auto* p = static_cast<const Bytef*>(data);
  while (size > 0) {
    const std::size_t piece = std::min(size, kMostPerCall);
    stream_.next_in = const_cast<Bytef*>(p);
    stream_.avail_in = static_cast<uInt>(piece);
    pump(Z_NO_FLUSH);
    p += piece;
    size -= piece;
  }
}

void GzipWriter::finish() {
  stream_.next_in = nullptr;
  stream_.avail_in = 0;
  pump(Z_FINISH);
}

}  // namespace brink::io
