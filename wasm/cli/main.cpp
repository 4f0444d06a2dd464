// motionseg: native command-line interface. Exit 0 on success, 2 on bad input with one
// "file:line: message" line on stderr, 1 on an internal error.
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <string>

#include "args.h"
#include "huge_pages.h"
#include "motionseg/error.h"

namespace {

const char* kUsage =
    "usage: motionseg COMMAND [options]\n"
    "  info MOTION [--asf ASF]                        skeleton, frames, key joints (JSON)\n"
    "  positions MOTION [--asf ASF] --frame N         world joint positions (JSON)\n"
    "  synth --out FILE.bvh --labels FILE.csv [--seed N] [--frames N]\n"
    "  segment MOTION [--asf ASF] [--k 5] [--nmax 60] [--clusters 0] [...]\n"
    "  eval MOTION [--asf ASF] --labels TRUTH.csv [segment options]\n"
    "  clips MOTION [--asf ASF] --out DIR [--labels SEGMENTS.csv] [--in-place] [--keep-format]\n"
    "                                                     one clip file per segment\n"
    "  score RESULT.csv --labels TRUTH.csv [--fps 120]  eval's scores for a segmentation made elsewhere\n"
    "  batch PATH... [--manifest FILE] [--out RESULTS.jsonl] [-j N] [--labels-pattern P]\n"
    "                                                     segment (and score) many files, N at a time\n"
    "  library build PATH... [--labels-pattern P] --out LIB.json | merge LIB... --out LIB.json | show LIB\n"
    "                                                     one vocabulary of behaviours over many takes\n"
    "  bench [--manifest bench/manifest.json] [--data DIR] [--out DIR]\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace motionseg::cli;
  preferHugePages(argv);
  const std::map<std::string, std::function<int(const Args&)>> commands = {
      {"info", commandInfo},   {"positions", commandPositions}, {"synth", commandSynth}, {"segment", commandSegment},
      {"eval", commandEval},   {"clips", commandClips},         {"score", commandScore}, {"bench", commandBench},
      {"batch", commandBatch}, {"library", commandLibrary}};
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  auto command = commands.find(argv[1]);
  if (command == commands.end()) {
    std::fprintf(stderr, "arguments:0: unknown command '%s'\n%s", argv[1], kUsage);
    return 2;
  }
  try {
    return command->second(
        parseArgs(argc, argv, 2, {"progress", "help", "in-place", "keep-format", "quick", "summary"}));
  } catch (const motionseg::InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "motionseg: out of memory\n");
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "motionseg: internal error: %s\n", error.what());
    return 1;
  }
}
