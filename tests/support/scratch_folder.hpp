// A fixture that gives each test a folder of its own: under the temp
// directory, named after the test and the process (ctest -j runs test
// programs side by side), emptied and given its sub-folders before the test
// and removed after it. out/ is where the command under test writes, so "no
// output" is "out/ is empty".
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace gspm::test {

// The scratch folders of this test program, removed when it exits (they
// piled up in /tmp by the hundred); GSPM_KEEP_TEST_FILES=1 keeps them for
// a look.
class ScratchFolders {
 public:
  static void removeAtExit(const std::filesystem::path& d) { instance().folders_.push_back(d); }

 private:
  static ScratchFolders& instance() {
    static ScratchFolders folders;
    return folders;
  }
  ~ScratchFolders() {
    if (std::getenv("GSPM_KEEP_TEST_FILES")) return;
    for (const std::filesystem::path& d : folders_) {
      std::error_code ignored;
      std::filesystem::remove_all(d, ignored);
    }
  }
  std::vector<std::filesystem::path> folders_;
};

// The folder <temp>/<name>-<pid>, emptied and created: one test's own (ctest
// -j runs test programs side by side, hence the pid), removed at exit.
inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  ScratchFolders::removeAtExit(d);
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
