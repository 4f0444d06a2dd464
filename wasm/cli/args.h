// Command-line arguments: one positional MOTION and --flag value pairs.
#pragma once
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace motionseg::cli {

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> flags;  // "--k 5" -> flags["k"] = "5"; "--progress" -> ""

  bool has(const std::string& name) const { return flags.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  // Throws InputError("arguments", 0, ...) when missing or not an integer / number.
  int getInt(const std::string& name, int fallback) const;
  double getDouble(const std::string& name, double fallback) const;
  std::string require(const std::string& name) const;
};

// Flags that take no value. "-j N" and "-jN" are --jobs N.
Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& switches);

// A mistyped option (--frame for --frames) would otherwise be ignored without a word:
// InputError("arguments", 0, "<command>: unknown option --x") for any flag not in `known`.
void requireKnownFlags(const Args& args, const char* command, const std::vector<std::string>& known);

// The single MOTION positional argument of a command; InputError("arguments", 0, ...) otherwise.
const std::string& motionArgument(const Args& args, const char* command);
// Writes text to path as it is (binary); InputError(path, 0, ...) when it cannot.
void writeTextFile(const std::string& path, const std::string& text);
// Prints a JSON document as one compact line on stdout (the format of every command).
void printJson(const nlohmann::json& document);

int commandInfo(const Args& args);
int commandPositions(const Args& args);
int commandSynth(const Args& args);
int commandSegment(const Args& args);
int commandEval(const Args& args);
int commandClips(const Args& args);
int commandScore(const Args& args);
int commandBench(const Args& args);
int commandBatch(const Args& args);
int commandLibrary(const Args& args);

}  // namespace motionseg::cli
