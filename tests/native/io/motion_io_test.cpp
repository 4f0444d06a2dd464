// readFile: what it refuses before reading a byte, and what it reads (files, pipes).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_run.h"
#include "motionseg/error.h"
#include "motionseg/io/motion_io.h"

using namespace motionseg;

namespace {

std::string errorOf(const std::string& path) {
  try {
    readFile(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

// Found by a hostile corpus: /dev/zero and a sparse file of 1 GiB + 1 byte were read whole
// (7-10 s, 1 GB) before the limit stopped them.
TEST(ReadFile, RefusesDevicesFoldersAndFilesOverTheLimitBeforeReading) {
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero:0: is a device, expected a file or a pipe");
  const auto folder = test::scratchFolder();
  EXPECT_EQ(errorOf(folder.string()), folder.string() + ":0: is a directory, expected a file");
  const std::string sparse = (folder / "sparse.bvh").string();
  { std::ofstream(sparse).put('x'); }
  std::filesystem::resize_file(sparse, kMaxFileBytes + 1);
  EXPECT_EQ(errorOf(sparse), sparse + ":0: file is larger than the 1 GiB limit");
  std::filesystem::remove(sparse);
  EXPECT_EQ(errorOf((folder / "none.bvh").string()).substr(folder.string().size()),
            "/none.bvh:0: cannot open: No such file or directory");
}

TEST(ReadFile, ReadsANamedPipe) {
  const std::string fifo = (test::scratchFolder() / "pipe.bvh").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string text(200'000, 'a');  // more than a pipe's buffer: read in several pieces
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
  const std::string read = readFile(fifo);
  writer.join();
  EXPECT_EQ(read, text);
  std::filesystem::remove(fifo);
}

// A file name may hold any byte but '/': the message stays one line.
TEST(ReadFile, MessagesStayOneLineWhateverTheFileName) {
  const std::string message = errorOf("/nowhere/a\nb\x01.bvh");
  EXPECT_EQ(message, "/nowhere/a\\x0Ab\\x01.bvh:0: cannot open: No such file or directory");
}
