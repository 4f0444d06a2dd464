// `motionseg batch PATH... [--list FILE] [--manifest FILE] [--out RESULTS.jsonl] [--jobs N]
//                  [--shard I/N] [--asf ASF] [--labels-pattern PATTERN] [segment options]`:
// segments (and, where labels are found, scores) many files, each in a child process of its
// own, N at a time; one JSON line per file, a progress line per file on stderr, and a summary
// table at the end. With --out the lines are appended to that file as each file ends, and a
// rerun skips the files it already holds as done (a file that failed is tried again). A bad
// file is reported in its line and the rest carried on; the exit status is 2 when any failed.
//
// Files: each PATH a BVH or AMC file, or a folder searched for them (recursively); --list, a
// file of paths, one per line (relative to it); --manifest, a CSV with the columns
// motion,asf,labels (relative to it) or the bench's JSON (its sequences with a "motion" and no
// "tempo"; the data folder as for bench: --data, $MOTIONSEG_DATA or the manifest's "data"). An
// AMC's ASF: the manifest's, else --asf, else the only ASF in its folder or the one whose name is
// the longest prefix of the AMC's (86.asf for 86_01.amc, HDM_bd.asf for HDM_bd_..._120.amc).
// Labels: the manifest's, else --labels-pattern with {stem} the motion's file name without its
// extension, relative to its folder (--labels-pattern '{stem}_zhou.csv'); none: segmented only.
// --shard I/N keeps the I-th of every N files of the list ordered by size, largest first (ties
// in name order; 1-based), so N machines run the same command with I = 1..N and together do
// every file once, with about the same bytes each; `batch --summary FILE...`
// prints the summary of their --out files together.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "args.h"
#include "children.h"
#include "manifest.h"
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

namespace fs = std::filesystem;

using Item = TakeFile;

const std::vector<std::string> kBatchFlags = {"list", "manifest",       "out",  "jobs",    "shard",
                                              "asf",  "labels-pattern", "data", "summary", "library"};

// "I/N": the I-th of every N files (1-based); {1, 1} when not given.
std::pair<int, int> parseShard(const Args& args) {
  if (!args.has("shard")) return {1, 1};
  const std::string text = args.get("shard");
  const std::size_t slash = text.find('/');
  // Whole decimal numbers only; an out-of-range one is refused, not wrapped.
  const auto number = [&](std::size_t from, std::size_t to, int& value) {
    const auto [end, error] = std::from_chars(text.data() + from, text.data() + to, value);
    return error == std::errc() && end == text.data() + to && from < to;
  };
  int index = 0, count = 0;
  if (slash == std::string::npos || !number(0, slash, index) || !number(slash + 1, text.size(), count) || count < 1 ||
      index < 1 || index > count)
    throw InputError("arguments", 0, "--shard expects I/N with 1 <= I <= N, got '" + text + "'");
  return {index, count};
}

// [[result label, truth label, frames], ...]: the frames each pair shares (unknown: "unknown"),
// so that a summary can match the library's behaviours to the labels once for all files.
nlohmann::json confusionJson(const std::vector<TruthSegment>& named, const std::vector<TruthSegment>& truth) {
  std::map<std::pair<std::string, std::string>, int> shared;
  for (const auto& [pair, frames] : sharedFrames(named, truth))
    shared[{pair.first.empty() ? "unknown" : pair.first, pair.second}] += frames;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [pair, frames] : shared) out.push_back({pair.first, pair.second, frames});
  return out;
}

// Segments (and scores) one file: its JSON line, or its error.
nlohmann::json runItem(const Item& item, const SegmentationParams& params, const Library* library) {
  const auto started = std::chrono::steady_clock::now();
  nlohmann::json out = {{"motion", item.motion},
                        {"asf", item.asf.empty() ? nlohmann::json() : nlohmann::json(item.asf)},
                        {"labels", item.labels.empty() ? nlohmann::json() : nlohmann::json(item.labels)}};
  try {
    std::vector<TruthSegment> truth;
    if (!item.labels.empty()) truth = parseLabelsCsv(readFile(item.labels), item.labels);
    const Motion motion = loadTakeFile(item);
    const SegmentationResult result = segmentMotion(motion, params);
    // A cut of one action: its label covers the take.
    if (truth.empty() && !item.label.empty()) truth.push_back({0, result.frames, item.label});
    out["ok"] = true;
    out["frames"] = result.frames;
    out["fps"] = result.fps;
    out["k"] = result.k;
    nlohmann::json segments = nlohmann::json::array();
    for (const Segment& s : result.segments)
      segments.push_back({{"start", s.start}, {"end", s.end}, {"cluster", s.cluster}});
    out["segments"] = segments;
    if (!item.labels.empty()) requireLabelsCoverMotion(truth, item.labels, result.frames, item.motion);
    if (!truth.empty()) {
      const nlohmann::json scores = scoresJson(evaluate(result.segments, truth, result.frames, result.fps));
      nlohmann::json kept = nlohmann::json::object();
      for (const char* key : {"accuracy", "tolerant_accuracy", "precision", "recall", "k", "k_true", "cuts",
                              "true_cuts", "correct_cuts", "median_cut_error_s"})
        kept[key] = scores[key];
      out["scores"] = kept;
    }
    if (library) {
      const std::vector<NamedSegment> named =
          applyLibrary(*library, describeTake(motion), result.segments, result.finerSegments);
      out["library"] = namedSegmentsJson(*library, named)["segments"];
      if (!truth.empty()) {
        const std::vector<TruthSegment> stretches = namedStretches(*library, named);
        out["names"] = nameScoresJson(evaluateNames(stretches, truth, libraryNames(*library)));
        out["confusion"] = confusionJson(stretches, truth);
      }
    }
  } catch (const InputError& error) {
    out["ok"] = false;
    out["error"] = error.what();
  } catch (const std::bad_alloc&) {
    out["ok"] = false;
    out["error"] = item.motion + ":0: out of memory";
  }
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

// The lines of a results file (--out), in order; a line that is not one (the last of an
// interrupted run, cut short) is passed over.
std::vector<nlohmann::json> resultLines(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
    if (entry.is_object() && entry.contains("motion") && entry["motion"].is_string()) lines.push_back(std::move(entry));
  }
  return lines;
}

bool endsInNewline(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file || file.tellg() <= 0) return true;  // empty (or unreadable): nothing to end
  file.seekg(-1, std::ios::end);
  return file.get() == '\n';
}

// The motions an earlier run wrote to `path` as done.
std::set<std::string> doneBefore(const std::string& path) {
  std::set<std::string> done;
  for (const nlohmann::json& entry : resultLines(path))
    if (entry.value("ok", false)) done.insert(entry["motion"].get<std::string>());
  return done;
}

std::string score(const nlohmann::json& line, const char* key) {
  if (!line.contains("scores")) return "-";
  char text[16];
  std::snprintf(text, sizeof text, "%.3f", line["scores"][key].get<double>());
  return text;
}

// The table of `lines`, then the counts and means; `skipped` files were done before, and
// `ending` closes the last line (how long it took). Returns the number of failed files.
int printSummary(std::FILE* to, const std::vector<nlohmann::json>& lines, std::size_t skipped,
                 const std::string& ending) {
  std::size_t width = 6;
  for (const nlohmann::json& line : lines) width = std::max(width, line["motion"].get<std::string>().size());
  std::fprintf(to, "%-*s %7s %3s %6s %8s %9s %6s %7s\n", int(width), "motion", "frames", "k", "k_true", "accuracy",
               "precision", "recall", "seconds");
  double sums[3] = {0, 0, 0};
  int scored = 0, failed = 0;
  for (const nlohmann::json& line : lines) {
    const std::string motion = line["motion"];
    if (!line.value("ok", false)) {
      ++failed;
      std::fprintf(to, "%-*s failed: %s\n", int(width), motion.c_str(), line.value("error", std::string()).c_str());
      continue;
    }
    const bool hasScores = line.contains("scores");
    if (hasScores) {
      ++scored;
      sums[0] += line["scores"]["accuracy"].get<double>();
      sums[1] += line["scores"]["precision"].get<double>();
      sums[2] += line["scores"]["recall"].get<double>();
    }
    std::fprintf(to, "%-*s %7d %3d %6s %8s %9s %6s %7.2f\n", int(width), motion.c_str(), line["frames"].get<int>(),
                 line["k"].get<int>(), hasScores ? std::to_string(line["scores"]["k_true"].get<int>()).c_str() : "-",
                 score(line, "accuracy").c_str(), score(line, "precision").c_str(), score(line, "recall").c_str(),
                 line["seconds"].get<double>());
  }
  std::fprintf(to, "%zu files: %zu done, %d failed, %zu skipped (done before)", lines.size() + skipped,
               lines.size() - std::size_t(failed), failed, skipped);
  if (scored > 0)
    std::fprintf(to, "; over the %d scored, mean accuracy %.3f, precision %.3f, recall %.3f", scored, sums[0] / scored,
                 sums[1] / scored, sums[2] / scored);
  // With a library: its names against the labels, and its behaviours matched to the labels once
  // for every file.
  double named = 0;
  int namedFiles = 0;
  std::map<std::string, int> resultIds, labelIds;
  std::vector<std::array<double, 3>> shared;
  for (const nlohmann::json& line : lines) {
    if (!line.value("ok", false) || !line.contains("names")) continue;
    named += line["names"]["accuracy"].get<double>();
    ++namedFiles;
    for (const nlohmann::json& entry : line["confusion"])
      shared.push_back({double(resultIds.emplace(entry[0].get<std::string>(), int(resultIds.size())).first->second),
                        double(labelIds.emplace(entry[1].get<std::string>(), int(labelIds.size())).first->second),
                        entry[2].get<double>()});
  }
  if (namedFiles > 0) {
    std::vector<double> confusion(resultIds.size() * labelIds.size(), 0.0);
    for (const auto& [r, l, frames] : shared) confusion[std::size_t(r) * labelIds.size() + std::size_t(l)] += frames;
    std::fprintf(
        to, "; with the library, over the %d scored: named accuracy %.3f, accuracy with one mapping for all %.3f",
        namedFiles, named / namedFiles, matchedAccuracy(confusion, int(resultIds.size()), int(labelIds.size())));
  }
  std::fprintf(to, "; %s\n", ending.c_str());
  return failed;
}

// `batch --summary RESULTS.jsonl...`: the summary of results files written by --out, on one
// machine or on many (one file per --shard), each motion as its last run left it (done when any
// run did it). Exit 2 when a motion is left failed, as the runs that wrote them.
int summariseResults(const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("arguments", 0, "batch --summary expects one or more results files (--out)");
  std::map<std::string, nlohmann::json> last;
  for (const std::string& path : paths) {
    if (!fs::is_regular_file(path)) throw InputError(path, 0, "cannot open the results file");
    for (nlohmann::json& entry : resultLines(path)) {
      nlohmann::json& kept = last[entry["motion"].get<std::string>()];
      if (kept.is_null() || entry.value("ok", false) || !kept.value("ok", false)) kept = std::move(entry);
    }
  }
  std::vector<nlohmann::json> lines;
  double seconds = 0;
  for (auto& [motion, entry] : last) {
    seconds += entry.value("seconds", 0.0);
    lines.push_back(std::move(entry));
  }
  char ending[64];
  std::snprintf(ending, sizeof ending, "%.1f s of work in %zu results file%s", seconds, paths.size(),
                paths.size() == 1 ? "" : "s");
  return printSummary(stdout, lines, 0, ending) > 0 ? 2 : 0;
}

}  // namespace

int commandBatch(const Args& args) {
  if (args.has("help")) {
    std::puts(
        "usage: motionseg batch PATH... [--list FILE] [--manifest FILE.csv|.json] [--out RESULTS.jsonl]\n"
        "         [--jobs N | -j N] [--shard I/N] [--asf ASF] [--labels-pattern '{stem}_labels.csv']\n"
        "         [--library LIB.json] [segment options]\n"
        "segments (and scores, where labels are found) every BVH and AMC file of the PATHs (folders searched),\n"
        "N at a time (default: the cores); prints one JSON line per file {motion, asf, labels, ok, error?, frames,\n"
        "fps, k, segments, scores?, seconds} (appended to --out, and a rerun skips the files done there), then a\n"
        "summary table; --shard I/N keeps every N-th file from the I-th of the list ordered by size, largest\n"
        "first, to split a list across machines or processes. --library names each file's segments with a\n"
        "behaviour library's, as segment --library does (library?, names?: their scores, confusion?: the\n"
        "frames of each name and label);\n"
        "the summary then adds the named accuracy and the accuracy with one mapping for all files.\n"
        "batch --summary RESULTS.jsonl... prints the summary of results files (one per shard, say).\n"
        "Exit 0 when every file was done, 2 when any failed (its line says why).");
    return 0;
  }
  requireKnownFlags(args, "batch", segmentingFlags(kBatchFlags));
  if (args.has("summary")) return summariseResults(args.positional);
  const SegmentationParams params = paramsFromJson(paramsJsonFromFlags(args, kBatchFlags));
  int jobs = args.has("jobs") ? args.getInt("jobs", 1) : availableCores();
  if (jobs < 1 || jobs > 256) throw InputError("arguments", 0, "--jobs must be in 1..256, got " + std::to_string(jobs));
  if (!kChildProcesses && jobs > 1) {
    std::fprintf(stderr,
                 "batch: WebAssembly has no child processes: one file at a time, not %d (for several cores, a process "
                 "per --shard, then batch --summary: docs/cli.md)\n",
                 jobs);
    jobs = 1;
  }
  const auto [shard, shards] = parseShard(args);
  // A bad library file should fail before any file is segmented.
  std::optional<Library> library;
  if (args.has("library")) library = libraryFromText(readFile(args.get("library")), args.get("library"));

  const std::vector<Item> all = collectTakeFiles(args, "batch");
  // Each motion's bytes stand for its work: the list is dealt to the shards largest first, so
  // that shards are alike in work and not only in count, and each shard starts its largest
  // files first, so that with -j N the longest is not the last to start while the others wait.
  std::vector<std::uintmax_t> bytes(all.size(), 0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(all[i].motion, error);
    if (!error) bytes[i] = size;
  }
  std::vector<std::size_t> largestFirst(all.size());
  std::iota(largestFirst.begin(), largestFirst.end(), std::size_t(0));
  std::stable_sort(largestFirst.begin(), largestFirst.end(),
                   [&](std::size_t x, std::size_t y) { return bytes[x] > bytes[y]; });
  const std::string outPath = args.get("out");
  const std::set<std::string> done = outPath.empty() ? std::set<std::string>() : doneBefore(outPath);
  std::vector<std::size_t> mine;  // this shard's, largest first
  std::size_t skipped = 0;
  for (std::size_t rank = 0; rank < largestFirst.size(); ++rank) {
    if (int(rank % std::size_t(shards)) != shard - 1) continue;
    if (done.count(all[largestFirst[rank]].motion))
      ++skipped;
    else
      mine.push_back(largestFirst[rank]);
  }
  // The lines and the summary keep the sorted list's order; the work goes by `order`.
  std::vector<std::size_t> sorted = mine;
  std::sort(sorted.begin(), sorted.end());
  std::vector<Item> items;
  for (std::size_t i : sorted) items.push_back(all[i]);
  std::vector<std::size_t> order;
  for (std::size_t i : mine)
    order.push_back(std::size_t(std::lower_bound(sorted.begin(), sorted.end(), i) - sorted.begin()));

  std::FILE* out = stdout;
  if (!outPath.empty() && !(out = std::fopen(outPath.c_str(), "ab")))
    throw InputError(outPath, 0, "cannot open the file to append to");
  // An interrupted run may have left its last line cut short: end it, so that the next line
  // is whole (resultLines passes over the cut one).
  if (out != stdout && !endsInNewline(outPath)) std::fputc('\n', out);

  const auto started = std::chrono::steady_clock::now();
  std::vector<nlohmann::json> lines(items.size());
  std::size_t finished = 0;
  runInChildren(
      items.size(), jobs,
      [&](std::size_t k) { return runItem(items[order[k]], params, library ? &*library : nullptr).dump(); },
      [&](std::size_t k, const ChildOutcome& child) {
        const std::size_t i = order[k];
        nlohmann::json line = child.died
                                  ? nlohmann::json{{"motion", items[i].motion},
                                                   {"ok", false},
                                                   {"error", items[i].motion + ":0: the child process died (signal " +
                                                                 std::to_string(child.signal) + ")"}}
                                  : nlohmann::json::parse(child.text);
        if (child.peakRssMb > 0) line["peak_rss_mb"] = child.peakRssMb;
        const std::string text = line.dump() + "\n";
        std::fwrite(text.data(), 1, text.size(), out);
        std::fflush(out);
        std::fprintf(stderr, "[%zu/%zu] %s: %s\n", ++finished, items.size(), items[i].motion.c_str(),
                     line.value("ok", false) ? (std::to_string(line["segments"].size()) + " segments").c_str()
                                             : line.value("error", std::string()).c_str());
        lines[i] = std::move(line);
      });
  if (out != stdout) std::fclose(out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char ending[64];
  std::snprintf(ending, sizeof ending, "%.1f s with %d job%s", wall, jobs, jobs == 1 ? "" : "s");
  return printSummary(outPath.empty() ? stderr : stdout, lines, skipped, ending) > 0 ? 2 : 0;
}

}  // namespace motionseg::cli
