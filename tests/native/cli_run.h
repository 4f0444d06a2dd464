// Running the native CLI from a test as a user would, and reading what it printed.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_data.h"

namespace motionseg::test {

struct CliOutput {
  int exit = -1;  // exit status; -1 when the CLI did not exit normally
  std::string out, err;
};

// One folder for the files of this test process, removed when the process ends.
inline const std::filesystem::path& scratchFolder() {
  struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("motionseg_tests_" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// One shell word: 'text', with any ' inside escaped.
inline std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `motionseg ARGUMENTS`, ARGUMENTS as the shell reads them (quote paths with shellQuote).
inline CliOutput runCli(const std::string& arguments) {
  static int calls = 0;
  const std::filesystem::path err = scratchFolder() / ("stderr_" + std::to_string(calls++) + ".txt");
  const std::string command = shellQuote(cliPath()) + " " + arguments + " 2>" + shellQuote(err.string());
  CliOutput output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.out.append(buffer, n);
  const int status = pclose(pipe);
  output.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.err = slurp(err);
  std::filesystem::remove(err);
  return output;
}

// The same with each argument one word.
inline CliOutput runCli(const std::vector<std::string>& arguments) {
  std::string line;
  for (const std::string& a : arguments) line += (line.empty() ? "" : " ") + shellQuote(a);
  return runCli(line);
}

}  // namespace motionseg::test
