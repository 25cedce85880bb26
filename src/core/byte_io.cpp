#include "core/byte_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/error.h"

namespace tilth {

std::uint64_t fnv1a(const char* bytes, std::size_t size, std::uint64_t h) {
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(bytes[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

void ByteReader::need(std::size_t count, std::size_t each) {
  // Written so that a corrupt count cannot overflow past the check (found by fuzzing).
  if (count > (bytes_.size() - pos_) / each)
    fail(fmt::format("is truncated (expected {} more items of {} bytes at byte {})", count, each,
                     pos_));
}

std::string ByteReader::get_string() {
  const auto size = static_cast<std::size_t>(get<std::uint64_t>());
  need(size, 1);
  std::string s(bytes_.data() + pos_, size);
  pos_ += size;
  return s;
}

std::size_t ByteReader::get_count(std::size_t limit, const char* message) {
  const auto count = get<std::uint64_t>();
  if (count > limit) fail(message);
  return static_cast<std::size_t>(count);
}

void ByteReader::fail(const std::string& message) const {
  throw InputError({file_}, what_ + " " + message);
}

namespace {

// Writes all of `size` bytes or returns the errno of the failure.
int write_all(int fd, const char* p, std::size_t size) {
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    size -= static_cast<std::size_t>(w);
  }
  return 0;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::vector<std::string_view>& parts,
                           bool sync) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path, std::strerror(errno));
  int err = 0;
  for (std::string_view part : parts)
    if (!err) err = write_all(fd, part.data(), part.size());
  // Why fsync before the rename: else a power cut can leave the new name on empty blocks.
  if (!err && sync && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (!err && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    throw OutputError(path, std::strerror(err));
  }
  if (sync) {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const int dir = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }
}

void write_framed_file(const std::string& path, const char (&magic)[8], std::uint32_t version,
                       const std::vector<char>& payload, bool sync) {
  const std::uint64_t size = payload.size();
  const std::uint64_t sum = fnv1a(payload.data(), payload.size());
  auto bytes = [](const auto& v) {
    return std::string_view(reinterpret_cast<const char*>(&v), sizeof(v));
  };
  write_file_atomically(path,
                        {std::string_view(magic, sizeof(magic)), bytes(version), bytes(size),
                         std::string_view(payload.data(), payload.size()), bytes(sum)},
                        sync);
}

FramedFile read_framed_file(const std::string& path, const char (&magic)[8],
                            std::uint32_t max_version, const std::string& what,
                            const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path}, "cannot open " + what);
  char head[8];
  FramedFile f;
  std::uint64_t size = 0;
  in.read(head, sizeof(head));
  in.read(reinterpret_cast<char*>(&f.version), sizeof(f.version));
  in.read(reinterpret_cast<char*>(&size), sizeof(size));
  if (!in || std::memcmp(head, magic, sizeof(head)) != 0)
    throw InputError({path}, fmt::format("not a tilth {} (bad magic)", what));
  if (f.version > max_version || f.version < 1)
    throw InputError({path}, fmt::format("{} format version {} is not supported (this build "
                                         "reads version {}); {}",
                                         what, f.version, max_version, hint));
  // The header's size must fit in the file: a corrupt one would allocate that much first.
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  const std::uint64_t after_header = sizeof(head) + sizeof(f.version) + sizeof(size);
  if (ec || file_size < after_header + sizeof(std::uint64_t) ||
      size > file_size - after_header - sizeof(std::uint64_t))
    throw InputError({path}, fmt::format("{} is truncated or its header is corrupt (it "
                                         "announces {} bytes)",
                                         what, size));
  f.payload.resize(size);
  in.read(f.payload.data(), static_cast<std::streamsize>(size));
  std::uint64_t sum = 0;
  in.read(reinterpret_cast<char*>(&sum), sizeof(sum));
  if (!in) throw InputError({path}, what + " is truncated");
  if (sum != fnv1a(f.payload.data(), f.payload.size()))
    throw InputError({path}, what + " checksum mismatch (corrupt file)");
  return f;
}

}  // namespace tilth
