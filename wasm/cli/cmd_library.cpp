// `motionseg library build PATH... [--list F] [--manifest F] [--asf ASF] [--labels-pattern P |
//                                  --truth-pattern P] --out LIB.json [segment options]`:
//   a behaviour library (library.h) from labelled takes (--labels-pattern: one behaviour per
//   label) or from takes segmented together (each segmented, then their clusters linked);
//   --truth-pattern scores that together against labels with one mapping for all takes.
// `motionseg library merge LIB.json... --out LIB.json`: libraries (of shards, say) as one.
// `motionseg library show LIB.json`: what a library holds.
// The library file: docs/library.md.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "args.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/labels.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/library/library_file.h"
#include "motionseg/report/report_library.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"
#include "segment_options.h"
#include "take_files.h"

namespace motionseg::cli {
namespace {

const std::vector<std::string> kBuildFlags = {"list",          "manifest", "asf", "labels-pattern",
                                              "truth-pattern", "data",     "out"};

const char* kLibraryUsage =
    "usage: motionseg library build PATH... [--list FILE] [--manifest FILE] [--asf ASF]\n"
    "                               [--labels-pattern P | --truth-pattern P] --out LIB.json [segment options]\n"
    "         with --labels-pattern ('{stem}_zhou.csv'): one behaviour per label of the takes' labels;\n"
    "         without: each take segmented, their clusters linked into one set of behaviours\n"
    "         (--truth-pattern then scores them against labels with one mapping for all takes)\n"
    "         prints {threshold, takes, behaviours:[{id, name, label, colour, segments, takes, seconds}],\n"
    "                 per_take: [{motion, k?, accuracy?}], together?: {accuracy, k, k_true}}\n"
    "       motionseg library merge LIB.json... --out LIB.json   (libraries of shards as one)\n"
    "       motionseg library show LIB.json\n"
    "the library file: docs/library.md\n";

int build(const Args& args) {
  requireKnownFlags(args, "library build", segmentingFlags(kBuildFlags));
  const std::string out = args.require("out");
  if (args.has("labels-pattern") && args.has("truth-pattern"))
    throw InputError("arguments", 0,
                     "library build: give --labels-pattern (a named library) or --truth-pattern (scores), not both");
  const SegmentationParams params = paramsFromJson(paramsJsonFromFlags(args, kBuildFlags));
  Args listing = args;
  listing.flags.erase("labels-pattern");
  listing.flags.erase("truth-pattern");
  const std::vector<TakeFile> files = collectTakeFiles(listing, "library build");
  // Named: every take labelled, by the pattern or a manifest's labels or label columns.
  const bool named = args.has("labels-pattern") ||
                     (!args.has("truth-pattern") && std::all_of(files.begin(), files.end(), [](const TakeFile& f) {
                       return !f.labels.empty() || !f.label.empty();
                     }));
  const std::string labelsPattern = args.has("labels-pattern") ? args.get("labels-pattern") : args.get("truth-pattern");

  std::vector<TakeSegments> takes;
  std::vector<std::vector<TruthSegment>> truths;
  nlohmann::json perTake = nlohmann::json::array();
  for (const TakeFile& file : files) {
    std::string labels = file.labels;
    if (!labelsPattern.empty()) {
      labels = labelsByPattern(labelsPattern, file.motion);
      std::error_code error;
      if (!std::filesystem::is_regular_file(labels, error))
        throw InputError(file.motion, 0, "no labels at " + labels + " (from the labels pattern)");
    }
    std::vector<TruthSegment> truth;
    if (!labels.empty()) truth = parseLabelsCsv(readFile(labels), labels);
    const Motion motion = loadTakeFile(file);
    TakeSegments take;
    take.take = {file.motion, motion.frameCount, motion.fps};
    take.context = describeTake(motion);
    nlohmann::json entry = {{"motion", file.motion}};
    if (!truth.empty()) requireLabelsCoverMotion(truth, labels, motion.frameCount, file.motion);
    if (truth.empty() && !file.label.empty()) truth.push_back({0, motion.frameCount, file.label});
    if (named) {
      take.segments = segmentsOfLabels(truth, take.names);
    } else {
      const SegmentationResult result = segmentMotion(motion, params);
      take.segments = result.segments;
      entry["k"] = result.k;
      if (!truth.empty()) entry["accuracy"] = evaluate(result.segments, truth, result.frames, result.fps).accuracy;
    }
    truths.push_back(std::move(truth));
    takes.push_back(std::move(take));
    perTake.push_back(entry);
  }
  const Library library = buildLibrary(takes);
  writeTextFile(out, libraryToJson(library).dump() + "\n");
  nlohmann::json report = librarySummaryJson(library);
  report["per_take"] = perTake;
  if (!named && !labelsPattern.empty()) {
    std::vector<int> frames;
    for (const TakeSegments& t : takes) frames.push_back(t.take.frames);
    const Scores together = evaluateTogether(segmentsOfTakes(library), truths, frames, takes.front().take.fps);
    report["together"] = {{"accuracy", together.accuracy}, {"k", together.k}, {"k_true", together.kTrue}};
  }
  printJson(report);
  return 0;
}

int merge(const Args& args) {
  requireKnownFlags(args, "library merge", {"out"});
  const std::string out = args.require("out");
  if (args.positional.size() < 2) throw InputError("arguments", 0, "library merge expects two library files or more");
  Library merged = libraryFromText(readFile(args.positional[1]), args.positional[1]);
  for (std::size_t i = 2; i < args.positional.size(); ++i)
    merged = mergeLibraries(merged, libraryFromText(readFile(args.positional[i]), args.positional[i]));
  writeTextFile(out, libraryToJson(merged).dump() + "\n");
  printJson(librarySummaryJson(merged));
  return 0;
}

int show(const Args& args) {
  requireKnownFlags(args, "library show", {});
  if (args.positional.size() != 2) throw InputError("arguments", 0, "library show expects one library file");
  printJson(librarySummaryJson(libraryFromText(readFile(args.positional[1]), args.positional[1])));
  return 0;
}

}  // namespace

int commandLibrary(const Args& args) {
  const std::string action = args.positional.empty() ? "" : args.positional[0];
  if (args.has("help") || action.empty()) {
    std::fputs(kLibraryUsage, action.empty() && !args.has("help") ? stderr : stdout);
    return args.has("help") ? 0 : 2;
  }
  Args rest = args;
  if (action == "build") {
    rest.positional.erase(rest.positional.begin());
    return build(rest);
  }
  if (action == "merge") return merge(args);
  if (action == "show") return show(args);
  throw InputError("arguments", 0, "library: unknown action '" + action + "' (build, merge or show)");
}

}  // namespace motionseg::cli
