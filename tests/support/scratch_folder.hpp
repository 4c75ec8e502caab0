// A fixture that gives each test a folder of its own: under the temp
// directory, named after the test and the process (ctest -j runs test
// programs side by side), emptied and given its sub-folders before the test
// and removed after it. out/ is where the command under test writes, so "no
// output" is "out/ is empty".
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gspm::test {

// The folder <temp>/<name>-<pid>, emptied and created: one test's own (ctest
// -j runs test programs side by side, hence the pid).
inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

class ScratchFolderTest : public ::testing::Test {
 protected:
  // The folder is <temp>/<prefix><test name>-<pid>, with out/ and `more` in it.
  explicit ScratchFolderTest(std::string prefix, std::vector<std::string> more = {})
      : prefix_(std::move(prefix)), subFolders_(std::move(more)) {
    subFolders_.push_back("out");
  }
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = freshFolder(prefix_ + info->name());
    for (const std::string& sub : subFolders_) std::filesystem::create_directories(root_ / sub);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::string out(const std::string& name) const { return (root_ / "out" / name).string(); }
  bool outIsEmpty() const { return std::filesystem::is_empty(root_ / "out"); }

  std::filesystem::path root_;

 private:
  std::string prefix_;
  std::vector<std::string> subFolders_;
};

}  // namespace gspm::test
