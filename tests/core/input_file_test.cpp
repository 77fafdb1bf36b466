// readInputFile: a regular file of bounded size is read whole; a folder, a device, a FIFO
// without a writer and an oversized (sparse) file are refused by name, without reading them.
#include "dustflow/core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/netcdf_test_util.h"
#include "dustflow/core/input_error.h"

namespace dustflow {
namespace {

std::string refusal(const std::string& path, std::size_t max_bytes = 1024) {
  try {
    readInputFile(path, "a test table", max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ARegularFileIsReadWhole) {
  test::ScratchDir dir;
  std::ofstream(dir.file("t.txt"), std::ios::binary) << "a\nline two\n";
  EXPECT_EQ(readInputFile(dir.file("t.txt"), "a test table", 1024), "a\nline two\n");
}

TEST(InputFile, WhatIsNotARegularFileIsRefusedByName) {
  test::ScratchDir dir;
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
  EXPECT_EQ(refusal(dir.path().string()), dir.path().string() + ": is a directory; expected a test table");
  EXPECT_NE(refusal("/dev/zero").find("/dev/zero: is not a regular file"), std::string::npos);
  EXPECT_NE(refusal(dir.file("fifo")).find("fifo: is not a regular file"), std::string::npos);
  EXPECT_EQ(refusal(dir.file("none")), dir.file("none") + ": no such file; expected a test table");
}

TEST(InputFile, AFileOverTheLimitIsRefusedBeforeItIsRead) {
  test::ScratchDir dir;
  const std::string big = dir.file("sparse.lnk");
  { std::ofstream(big, std::ios::binary) << "x"; }
  std::filesystem::resize_file(big, std::uintmax_t(2) << 30);  // 2 GiB, sparse
  EXPECT_EQ(refusal(big, 16u << 20), big + ": is 2048 MiB; expected a test table of at most 16 MiB");
  EXPECT_EQ(refusal(big, 2048), big + ": is 2048 MiB; expected a test table of at most 2048 bytes");
}

}  // namespace
}  // namespace dustflow
