// A share of a binary PLY read by byte offsets: the share's vertices are fixed-size records at a
// known place in the file, so the share is itself a PLY (the header's vertex properties over the
// share's records) that the serial reader reads as it reads the whole file.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <string>

#include "io/formats.hpp"
#include "io/io_error.hpp"
#include "io/partial_read.hpp"
#include "io/ply_header.hpp"

namespace brink::io {
namespace {

class OpenFile {
 public:
  explicit OpenFile(const std::filesystem::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd_ < 0) throw_input(path, "cannot open: {}", std::strerror(errno));
    struct stat info {};
    if (::fstat(fd_, &info) != 0) throw_input(path, "cannot stat: {}", std::strerror(errno));
    if (!S_ISREG(info.st_mode)) {
      ::close(fd_);
      throw_input(path, "is not a regular file");
    }
    size_ = static_cast<std::size_t>(info.st_size);
  }
  ~OpenFile() { ::close(fd_); }
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;

  std::size_t size() const { return size_; }
  // `count` bytes from `offset` into `out`; fewer only at the end of the file.
  std::size_t read(std::size_t offset, std::size_t count, char* out) const {
    std::size_t done = 0;
    while (done < count) {
      const ssize_t got = ::pread(fd_, out + done, count - done, static_cast<off_t>(offset + done));
      if (got < 0) {
        if (errno == EINTR) continue;
        throw_input(path_, "byte {}: read failed: {}", offset + done, std::strerror(errno));
      }
      if (got == 0) break;
      done += static_cast<std::size_t>(got);
    }
    return done;
  }

 private:
  const std::filesystem::path& path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

// The header's bytes, up to and including the end_header line (or the whole file when it has none,
// for the header parser to report).
std::string header_bytes(const std::filesystem::path& path, const OpenFile& file) {
  if (file.size() == 0) throw_input(path, "empty file");
  std::string bytes;
  for (std::size_t want = 4096;; want *= 4) {
    const std::size_t have = bytes.size();
    const std::size_t take = std::min(want, file.size()) - have;
    bytes.resize(have + take);
    bytes.resize(have + file.read(have, take, bytes.data() + have));
    const std::size_t end = bytes.find("end_header", have > 16 ? have - 16 : 0);
    if (end != std::string::npos) {
      const std::size_t eol = bytes.find('\n', end);
      if (eol != std::string::npos) return bytes.substr(0, eol + 1);
    }
    if (bytes.size() == file.size()) return bytes;
  }
}

struct VertexLayout {
  PlyHeader header;
  std::size_t vertex = 0;  // the vertex element's index
  std::size_t offset = 0;  // its first byte in the file
};

std::optional<VertexLayout> vertex_layout(const std::filesystem::path& path, const OpenFile& file,
                                          const ReadOptions& options) {
  VertexLayout layout;
  layout.header = parse_ply_header(path, header_bytes(path, file));
  const PlyHeader& header = layout.header;
  if (header.ascii) return std::nullopt;
  std::size_t offset = header.body_offset;
  layout.vertex = header.elements.size();
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex") {
      layout.vertex = e;
      break;
    }
    if (element.has_lists()) return std::nullopt;
    offset += element.count * element.record_bytes();
  }
  if (layout.vertex == header.elements.size()) throw_input(path, "header: no 'vertex' element");
  const PlyElement& vertices = header.elements[layout.vertex];
  if (vertices.has_lists() || vertices.record_bytes() == 0) return std::nullopt;
  bool has_z = false;
  for (const PlyProperty& property : vertices.properties) has_z |= property.name == "z";
  if (options.dim == 2 && has_z && !header.brink_2d) return std::nullopt;
  if (vertices.count == 0) throw_input(path, "no particles (element 'vertex' has 0 entries)");
  const std::size_t record = vertices.record_bytes();
  if (offset > file.size() || (file.size() - offset) / record < vertices.count)
    throw_input(path, "vertex {}: unexpected end of file (truncated binary data)",
                offset > file.size() ? 0 : (file.size() - offset) / record);
  layout.offset = offset;
  return layout;
}

// The header of a PLY holding only `count` of the file's vertices.
std::string share_header(const PlyHeader& header, const PlyElement& vertices, std::size_t count) {
  std::string s = "ply\nformat ";
  s += header.byte_order == ByteOrder::little ? "binary_little_endian 1.0\n" : "binary_big_endian 1.0\n";
  if (header.brink_2d) s += "comment " + std::string(kPly2dComment) + "\n";
  s += "element vertex " + std::to_string(count) + "\n";
  for (const PlyProperty& property : vertices.properties)
    s += "property " + std::string(ply_type_name(property.type)) + " " + property.name + "\n";
  return s + "end_header\n";
}

// The share's bytes in pages of their own (mmap): freeing a buffer this size through malloc would
// raise glibc's mmap threshold to it, and the detection's later buffers would then come from the
// heap and fragment it (7 MB more peak memory per rank at 1.9M particles over 2 ranks).
class PageBuffer {
 public:
  explicit PageBuffer(std::size_t size) : size_(size) {
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<char*>(p);
  }
  ~PageBuffer() { ::munmap(data_, size_); }
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;
  char* data() const { return data_; }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace

std::optional<std::size_t> ply_vertex_range_count(const std::filesystem::path& path,
                                                  const ReadOptions& options) {
  const OpenFile file(path);
  const auto layout = vertex_layout(path, file, options);
  if (!layout) return std::nullopt;
  return layout->header.elements[layout->vertex].count;
}

ParticleData read_ply_vertex_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                                   const ReadOptions& options) {
  const OpenFile file(path);
  const auto layout = vertex_layout(path, file, options);
  if (!layout) throw_internal(path, "not a PLY that can be read by vertex ranges");
  const PlyElement& vertices = layout->header.elements[layout->vertex];
  if (begin >= end || end > vertices.count)
    throw_internal(path, "vertex range {}..{} outside the file's {} vertices", begin, end, vertices.count);
  const std::size_t record = vertices.record_bytes(), count = end - begin;
  const std::string header = share_header(layout->header, vertices, count);
  const std::size_t size = header.size() + count * record;
  const PageBuffer bytes(size);
  std::memcpy(bytes.data(), header.data(), header.size());
  if (file.read(layout->offset + begin * record, count * record, bytes.data() + header.size()) !=
      count * record)
    throw_input(path, "vertex {}: unexpected end of file (the file shrank while being read)", begin);
  return read_ply(path, std::string_view(bytes.data(), size), options, begin);
}

}  // namespace brink::io
