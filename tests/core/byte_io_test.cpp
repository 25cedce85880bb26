// core/byte_io: what a writer puts a reader gets back; a count past the end, a wrong magic,
// version, size or checksum is refused with a message (never a read past the buffer); a
// file that cannot be written is an OutputError and leaves no temporary file.
#include "core/byte_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/error.h"

namespace tilth {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'T', 'E', 'S', 'T', 'F', 'I', 'L', 'E'};

TEST(ByteIo, WhatIsWrittenIsReadBack) {
  ByteWriter w;
  w.put(std::uint32_t{7});
  w.put(-2.5);
  w.put_vector(std::vector<std::uint16_t>{1, 2, 3});
  w.put_string("liquid");
  w.put_vector(std::vector<double>{});
  ByteReader r(w.bytes(), "f", "test file");
  EXPECT_EQ(r.get<std::uint32_t>(), 7u);
  EXPECT_EQ(r.get<double>(), -2.5);
  std::vector<std::uint16_t> v;
  r.get_vector(v);
  EXPECT_EQ(v, (std::vector<std::uint16_t>{1, 2, 3}));
  EXPECT_EQ(r.get_string(), "liquid");
  std::vector<double> e{1.0};
  r.get_vector(e);
  EXPECT_TRUE(e.empty());
  EXPECT_TRUE(r.at_end());
}

TEST(ByteIo, ACountPastTheEndIsRefusedBeforeAllocating) {
  ByteWriter w;
  w.put(std::uint64_t{1} << 62);  // a count no file holds
  ByteReader r(w.bytes(), "f", "test file");
  std::vector<double> v;
  try {
    r.get_vector(v);
    FAIL() << "a count past the end must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test file is truncated"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(v.empty());
}

TEST(ByteIo, FramedFilesRefuseWrongMagicVersionSizeAndChecksum) {
  const fs::path dir = fs::temp_directory_path() / ("tilth_byte_io_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "a.bin").string();
  const std::vector<char> payload(1000, 'x');
  write_framed_file(path, kMagic, 2, payload, true);
  FramedFile f = read_framed_file(path, kMagic, 2, "test file", "make it again");
  EXPECT_EQ(f.version, 2u);
  EXPECT_EQ(f.payload, payload);
  auto refused = [&](const std::string& expected) {
    try {
      read_framed_file(path, kMagic, 2, "test file", "make it again");
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  EXPECT_THROW(read_framed_file(path, kMagic, 1, "test file", "make it again"), InputError);
  auto patch = [&](std::streamoff at, char c) {
    std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(at);
    io.put(c);
  };
  patch(500, 'y');  // in the payload
  refused("checksum mismatch");
  patch(500, 'x');
  patch(0, 'X');  // the magic
  refused("bad magic");
  patch(0, 'T');
  patch(12 + 4, '\x7f');  // the size's high bytes: more than the file holds
  refused("truncated or its header is corrupt");
  patch(12 + 4, '\0');
  fs::resize_file(path, fs::file_size(path) - 4);  // cut
  refused("truncated");
  fs::remove_all(dir);
}

TEST(ByteIo, AFileThatCannotBeWrittenIsAnOutputErrorAndLeavesNoTemporary) {
  const fs::path dir =
      fs::temp_directory_path() / ("tilth_byte_io_missing_" + std::to_string(getpid()));
  try {
    write_file_atomically((dir / "a.txt").string(), {"text"}, false);
    FAIL() << "a missing folder must be refused";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace tilth
