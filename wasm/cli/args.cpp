#include "args.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motionseg/error.h"

namespace motionseg::cli {

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = flags.find(name);
  return it == flags.end() ? fallback : it->second;
}

std::string Args::require(const std::string& name) const {
  auto it = flags.find(name);
  if (it == flags.end() || it->second.empty()) throw InputError("arguments", 0, "missing --" + name);
  return it->second;
}

int Args::getInt(const std::string& name, int fallback) const {
  auto it = flags.find(name);
  if (it == flags.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  long value = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno == ERANGE || value < -2147483647L || value > 2147483647L)
    throw InputError("arguments", 0, "--" + name + " expects an integer, got '" + it->second + "'");
  return int(value);
}

double Args::getDouble(const std::string& name, double fallback) const {
  auto it = flags.find(name);
  if (it == flags.end()) return fallback;
  char* end = nullptr;
  double value = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0')
    throw InputError("arguments", 0, "--" + name + " expects a number, got '" + it->second + "'");
  return value;
}

void requireKnownFlags(const Args& args, const char* command, const std::vector<std::string>& known) {
  for (const auto& [name, value] : args.flags)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError("arguments", 0, std::string(command) + ": unknown option --" + name);
}

const std::string& motionArgument(const Args& args, const char* command) {
  if (args.positional.size() != 1)
    throw InputError("arguments", 0,
                     std::string(command) + " expects one MOTION file (BVH, or AMC with --asf ASF), got " +
                         std::to_string(args.positional.size()));
  return args.positional[0];
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw InputError(path, 0, std::string("cannot create the file: ") + std::strerror(errno));
  file.write(text.data(), std::streamsize(text.size()));
  file.close();
  if (!file) throw InputError(path, 0, std::string("cannot write the file: ") + std::strerror(errno));
}

void printJson(const nlohmann::json& document) {
  const std::string text = document.dump() + "\n";
  std::fwrite(text.data(), 1, text.size(), stdout);
}

Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& switches) {
  Args args;
  for (int i = first; i < argc; ++i) {
    std::string token = argv[i];
    if (token.rfind("-j", 0) == 0) {  // make's spelling of --jobs
      if (token.size() == 2 && i + 1 >= argc) throw InputError("arguments", 0, "-j expects a value");
      args.flags["jobs"] = token.size() > 2 ? token.substr(2) : argv[++i];
      continue;
    }
    if (token.rfind("--", 0) == 0 && token.size() > 2) {
      std::string name = token.substr(2);
      auto eq = name.find('=');
      if (eq != std::string::npos) {
        args.flags[name.substr(0, eq)] = name.substr(eq + 1);
        continue;
      }
      bool isSwitch = false;
      for (const auto& s : switches) isSwitch |= (s == name);
      if (isSwitch) {
        args.flags[name] = "";
      } else {
        if (i + 1 >= argc) throw InputError("arguments", 0, "--" + name + " expects a value");
        args.flags[name] = argv[++i];
      }
    } else {
      args.positional.push_back(token);
    }
  }
  return args;
}

}  // namespace motionseg::cli
