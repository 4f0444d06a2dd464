// `motionseg segment MOTION [--asf ASF] [params]`: the segmentation JSON (report.h).
// `motionseg eval MOTION [--asf ASF] --labels TRUTH.csv [params]`: scores of the final (ACA)
// and initial (CFSFDP) segmentations against the truth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "args.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/library/library_file.h"
#include "motionseg/report/report_library.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"
#include "segment_options.h"

namespace motionseg::cli {

nlohmann::json paramsJsonFromFlags(const Args& args, const std::vector<std::string>& commandFlags) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : args.flags) {
    const bool commandFlag = std::find(commandFlags.begin(), commandFlags.end(), name) != commandFlags.end();
    if (name != "asf" && name != "labels" && name != "progress" && name != "help" && !commandFlag) params[name] = value;
  }
  return params;
}

std::vector<std::string> segmentingFlags(std::vector<std::string> commandFlags) {
  for (const ParameterInfo& p : parameterInfo()) commandFlags.push_back(p.name);
  commandFlags.insert(commandFlags.end(), {"method", "without"});
  return commandFlags;
}

ProgressFn progressBar(bool enabled) {
  if (!enabled) return {};
  auto last = std::make_shared<std::pair<std::string, int>>("", -1);
  return [last](const std::string& stage, double fraction) {
    const int percent = int(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0));
    if (stage == last->first && percent == last->second) return;
    *last = {stage, percent};
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\r%-8s [%s%s] %3d%%", stage.c_str(), std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '-').c_str(), percent);
    std::fflush(stderr);
  };
}

void finishProgressBar(bool enabled) {
  if (enabled) std::fputs("\n", stderr);
}

SegmentedMotion loadAndSegment(const Args& args, const char* command, const std::vector<std::string>& commandFlags,
                               const MotionLoader& load) {
  const std::string& path = motionArgument(args, command);
  const SegmentationParams params = paramsFromJson(paramsJsonFromFlags(args, commandFlags));
  SegmentedMotion run;
  const auto started = std::chrono::steady_clock::now();
  run.motion = load(path, args.get("asf"));
  run.parseMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const bool progress = args.has("progress");
  run.result = segmentMotion(run.motion, params, progressBar(progress));
  finishProgressBar(progress);
  return run;
}

namespace {

const std::vector<std::string> kLibraryFlags = {"library", "csv"};

std::optional<Library> libraryOfFlag(const Args& args) {
  if (!args.has("library")) return std::nullopt;
  const std::string path = args.get("library");
  return libraryFromText(readFile(path), path);
}

}  // namespace

int commandSegment(const Args& args) {
  if (args.has("help")) {
    std::string additions;
    for (const AdditionInfo& a : additionInfo()) additions += std::string(additions.empty() ? "" : ", ") + a.name;
    std::printf(
        "usage: motionseg segment MOTION [--asf ASF] [--progress] [--library LIB.json [--csv NAMES.csv]]\n%s\n"
        "prints {frames, fps, k, segments:[{start,end,cluster}], splices, time_scale, rest, initial, aca, "
        "cut_decisions,\n"
        "        params, timings_ms, library?: {segments:[{start,end,behaviour,label,nearest,distance}]}}\n"
        "--library names each segment with the nearest behaviour of a library (unknown when none is near;\n"
        "a segment that holds two behaviours is cut between them, docs/library.md);\n"
        "--csv writes those names as a labels CSV\n",
        parameterUsage("         ", 96).c_str());
    for (const ParameterInfo& p : parameterInfo()) std::printf("  --%-16s %s\n", p.name, p.help);
    std::printf(
        "  --%-16s the paper as published, without motionseg's additions (docs/pipeline.md)\n"
        "  --%-16s additions to leave out, comma-separated: %s\n",
        "method paper", "without", additions.c_str());
    return 0;
  }
  // A bad library file should not cost a whole segmentation.
  const std::optional<Library> library = libraryOfFlag(args);
  SegmentedMotion run = loadAndSegment(args, "segment", kLibraryFlags);
  nlohmann::json out = segmentationJson(run.result, run.parseMs);
  if (library) {
    const std::vector<NamedSegment> named =
        applyLibrary(*library, describeTake(run.motion), run.result.segments, run.result.finerSegments);
    out["library"] = namedSegmentsJson(*library, named);
    if (args.has("csv")) {
      std::vector<TruthSegment> stretches = namedStretches(*library, named);
      for (TruthSegment& s : stretches)
        if (s.label.empty()) s.label = "unknown";
      writeTextFile(args.get("csv"), writeLabelsCsv(stretches));
    }
  } else if (args.has("csv")) {
    throw InputError("arguments", 0, "segment: --csv writes the library's names; give --library LIB.json");
  }
  printJson(out);
  return 0;
}

int commandEval(const Args& args) {
  if (args.has("help")) {
    std::puts(
        "usage: motionseg eval MOTION [--asf ASF] --labels TRUTH.csv [--library LIB.json] [segment options]\n"
        "prints {accuracy, precision, recall, k, k_true, cuts, true_cuts, correct_cuts, ...,\n"
        "        initial:{the same for the CFSFDP segmentation},\n"
        "        names?: {accuracy, known_accuracy, unknown_accuracy, ...} (--library: its names against the labels)}");
    return 0;
  }
  motionArgument(args, "eval");
  const std::string labelsPath = args.require("labels");
  // The truth is read first: a bad CSV should not cost a whole segmentation.
  const std::vector<TruthSegment> truth = parseLabelsCsv(readFile(labelsPath), labelsPath);
  const std::optional<Library> library = libraryOfFlag(args);
  SegmentedMotion run = loadAndSegment(args, "eval", kLibraryFlags);
  requireLabelsCoverMotion(truth, labelsPath, run.result.frames, args.positional[0]);
  const Scores final = evaluate(run.result.segments, truth, run.result.frames, run.result.fps);
  const Scores initial = evaluate(run.result.initialSegments, truth, run.result.frames, run.result.fps);
  nlohmann::json out = evaluationJson(final, initial);
  if (library) {
    const std::vector<NamedSegment> named =
        applyLibrary(*library, describeTake(run.motion), run.result.segments, run.result.finerSegments);
    out["names"] = nameScoresJson(evaluateNames(namedStretches(*library, named), truth, libraryNames(*library)));
  }
  printJson(out);
  return 0;
}

}  // namespace motionseg::cli
