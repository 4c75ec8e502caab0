// Runs the gspm binary as a user would (from the source folder, no stdin) and
// captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/scratch_folder.hpp"

namespace gspm::test {

struct CommandRun {
  int exitCode = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// `args` as on a shell command line after `gspm`.
inline CommandRun runGspm(const std::string& args) {
  static int counter = 0;
  namespace fs = std::filesystem;
  static const fs::path dir = freshFolder("gspm-run");  // removed at exit
  const std::string n = std::to_string(counter++);
  const fs::path out = dir / (std::string("o") += n) += ".txt";
  const fs::path err = dir / (std::string("e") += n) += ".txt";
  std::ostringstream cmd;  // (string + chains trip a false -Wrestrict in GCC 12)
  cmd << "cd " << GSPM_SOURCE_DIR << " && " << GSPM_GSPM_BINARY << " " << args << " >"
      << out.string() << " 2>" << err.string() << " </dev/null";
  const int status = std::system(cmd.str().c_str());
  CommandRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Test-name suffix from a parameter whose first member is a file name:
// "bad-nan-vertex.json" -> "bad_nan_vertex".
struct FileStemName {
  template <typename Info>
  std::string operator()(const Info& info) const {
    std::string name = info.param.first;
    name = name.substr(0, name.find('.'));
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
  }
};

}  // namespace gspm::test
