// Binary files that cannot be trusted blindly (bed files, checkpoints): a byte buffer
// written field by field, a reader that checks every count against what is left, and the
// framing both use on disk: magic, format version, payload size, payload, FNV-1a checksum.
// Written under a temporary name, synced and renamed, so a killed or failed write never
// leaves half a file under the real name.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace tilth {

// 64-bit FNV-1a of `size` bytes, continuing from `h` (Fowler, Noll, Vo).
std::uint64_t fnv1a(const char* bytes, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL);

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof(T));
  }
  // The first n elements, no count (the reader knows n).
  template <class T>
  void put_array(const std::vector<T>& v, std::size_t n) {
    // Through void*: Eigen vectors are plain doubles but not formally trivially copyable.
    append(v.data(), n * sizeof(T));
  }
  // The count, then the elements.
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    put_array(v, v.size());
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    append(s.data(), s.size());
  }
  const std::vector<char>& bytes() const { return bytes_; }
  std::vector<char>& bytes() { return bytes_; }

 private:
  // Why resize and memcpy, not insert: GCC 12 warns falsely (stringop-overflow) on the
  // inlined insert into an empty vector.
  void append(const void* p, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + size);
    std::memcpy(bytes_.data() + at, p, size);
  }

  std::vector<char> bytes_;
};

// Reads what a ByteWriter wrote; throws InputError({file}, "<what> is truncated ...") when a
// count asks for more than is left, so a corrupt count never allocates or reads past the end.
class ByteReader {
 public:
  ByteReader(const std::vector<char>& bytes, std::string file, std::string what)
      : bytes_(bytes), file_(std::move(file)), what_(std::move(what)) {}
  void need(std::size_t count, std::size_t each);
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(1, sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_array(std::vector<T>& v, std::size_t n) {
    need(n, sizeof(T));
    v.resize(n);
    // Why the test: an empty vector's data() may be null, and memcpy to null is undefined
    // even for 0 bytes (found by fuzz_checkpoint under UBSan).
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    get_array(v, static_cast<std::size_t>(get<std::uint64_t>()));
  }
  std::string get_string();
  // A count that must not exceed `limit` (e.g. clumps <= particles): else "<what> <message>".
  std::size_t get_count(std::size_t limit, const char* message);
  std::size_t position() const { return pos_; }
  void seek(std::size_t pos) {
    if (pos > bytes_.size()) fail("is truncated");
    pos_ = pos;
  }
  bool at_end() const { return pos_ == bytes_.size(); }
  // Throws InputError "<what> <message>" (for the caller's own consistency checks).
  [[noreturn]] void fail(const std::string& message) const;

 private:
  const std::vector<char>& bytes_;
  std::size_t pos_ = 0;
  std::string file_, what_;
};

// What a framed file holds after its checks passed.
struct FramedFile {
  std::uint32_t version = 0;
  std::vector<char> payload;
};

// Writes the parts, in order, to `path` + ".tmp", renames it to `path`; with `sync`, fsyncs
// the file before the rename and the folder after. Throws OutputError with the system's
// reason (a full disk, a folder that cannot be written); the temporary file is removed then.
void write_file_atomically(const std::string& path, const std::vector<std::string_view>& parts,
                           bool sync);

// Writes magic (8 bytes), version, size, payload, checksum to `path` + ".tmp", fsyncs it,
// renames it to `path` and (sync) fsyncs the folder. Throws OutputError with the system's
// reason (a full disk, a folder that cannot be written); the temporary file is removed then.
void write_framed_file(const std::string& path, const char (&magic)[8], std::uint32_t version,
                       const std::vector<char>& payload, bool sync);
// Reads and checks a framed file: magic, version in [1, max_version], size within the file,
// checksum. `what` names the kind in messages ("bed file", "checkpoint"); `hint` follows
// the version message (what to do instead). Throws InputError({path}, ...).
FramedFile read_framed_file(const std::string& path, const char (&magic)[8],
                            std::uint32_t max_version, const std::string& what,
                            const std::string& hint);

}  // namespace tilth
