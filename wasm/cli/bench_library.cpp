// `motionseg bench`'s behaviour library scenarios: the manifest's "library" entries
// (bench/README.md), each measured in this process (the library's own cost is small; the
// segmentations it needs are timed by the sequences' rows already).
#include "bench_library.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "bench_sequences.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/library/library.h"
#include "motionseg/report/report_library.h"
#include "motionseg/segmentation/parameters.h"

namespace motionseg::cli {

#ifndef __EMSCRIPTEN__
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A take as a scenario uses it: its motion's context, its truth, and (when segmented) its
// segments.
struct Take {
  std::string name;
  Sequence sequence;
  TakeContext context;
  SegmentationResult result;
};

class Scenarios {
 public:
  Scenarios(const nlohmann::json& manifest, fs::path data, std::string manifestPath)
      : manifest_(manifest),
        data_(std::move(data)),
        path_(std::move(manifestPath)),
        params_(paramsFromJson(manifest.value("params", nlohmann::json::object()))) {}

  // A sequence of the manifest by name, loaded afresh.
  Sequence load(const std::string& name) const {
    for (std::size_t i = 0; i < manifest_["sequences"].size(); ++i) {
      const nlohmann::json& entry = manifest_["sequences"][i];
      if (entry.value("name", std::string()) != name) continue;
      double parseMs = 0;
      return loadSequence(entry, data_, path_ + " sequence " + std::to_string(i + 1), parseMs);
    }
    throw InputError(path_, 0, "the library scenario names a sequence '" + name + "' the manifest does not have");
  }

  // The same, loaded, described and segmented once for every scenario.
  const Take& sequence(const std::string& name) {
    auto found = takes_.find(name);
    if (found != takes_.end()) return found->second;
    Take take;
    take.name = name;
    take.sequence = load(name);
    take.context = describeTake(take.sequence.motion);
    take.result = segmentMotion(take.sequence.motion, params_);
    return takes_.emplace(name, std::move(take)).first->second;
  }

  std::vector<const Take*> sequences(const nlohmann::json& names, const std::string& where) {
    if (!names.is_array() || names.empty()) throw InputError(where, 0, "expected \"sequences\": an array of names");
    std::vector<const Take*> out;
    for (const auto& name : names) out.push_back(&sequence(name.get<std::string>()));
    return out;
  }

  const SegmentationParams& params() const { return params_; }
  const fs::path& data() const { return data_; }

 private:
  const nlohmann::json& manifest_;
  fs::path data_;
  std::string path_;
  SegmentationParams params_;
  std::map<std::string, Take> takes_;
};

TakeSegments labelled(const Take& take) {
  TakeSegments t;
  t.take = {take.name, take.sequence.motion.frameCount, take.sequence.motion.fps};
  t.context = take.context;
  t.segments = segmentsOfLabels(take.sequence.truth, t.names);
  return t;
}

TakeSegments segmented(const Take& take) {
  TakeSegments t;
  t.take = {take.name, take.sequence.motion.frameCount, take.sequence.motion.fps};
  t.context = take.context;
  t.segments = take.result.segments;
  return t;
}

// Cuts of the HDM05 cuts CSVs: each a labelled take of one action (its rows' frames).
struct Cut {
  std::string path, actor, label;
  int start = 0, end = 0;  // 0-based, end exclusive
};
std::vector<Cut> cutsOf(const nlohmann::json& csvs, const fs::path& data, const std::string& where) {
  if (!csvs.is_array()) throw InputError(where, 0, "expected \"cuts_csv\": an array of file names");
  std::vector<Cut> cuts;
  for (const auto& csv : csvs) {
    const fs::path csvPath = data / csv.get<std::string>();
    std::map<std::string, CutInfo> rows;
    readCutsCsv(csvPath.string(), rows);
    for (const auto& [file, info] : rows)
      cuts.push_back({(csvPath.parent_path() / file).string(), info.actor, info.label, info.start - 1, info.end});
  }
  return cuts;
}

TakeSegments cutTake(const Cut& cut, const fs::path& asf) {
  const Motion motion = loadMotionFiles(cut.path, asf.string());
  TakeSegments t;
  t.take = {cut.path, motion.frameCount, motion.fps};
  t.context = describeTake(motion);
  t.segments = {{cut.start, std::min(cut.end, motion.frameCount), 0}};
  t.names = {cut.label};
  return t;
}

nlohmann::json together(Scenarios& s, const nlohmann::json& entry, const std::string& where) {
  const std::vector<const Take*> takes = s.sequences(entry["sequences"], where);
  std::vector<TakeSegments> parts;
  double alone = 0;
  for (const Take* t : takes) {
    parts.push_back(segmented(*t));
    alone += evaluate(t->result.segments, t->sequence.truth, t->result.frames, t->result.fps).accuracy;
  }
  const Library library = buildLibrary(parts);
  std::vector<std::vector<TruthSegment>> truths;
  std::vector<int> frames;
  for (const Take* t : takes) truths.push_back(t->sequence.truth), frames.push_back(t->result.frames);
  const Scores scores = evaluateTogether(segmentsOfTakes(library), truths, frames, takes.front()->result.fps);
  return {{"accuracy", scores.accuracy},
          {"alone_accuracy", alone / double(takes.size())},
          {"k", scores.k},
          {"k_true", scores.kTrue}};
}

nlohmann::json openSet(Scenarios& s, const nlohmann::json& entry, const std::string& where) {
  const std::vector<const Take*> takes = s.sequences(entry["sequences"], where);
  nlohmann::json each = nlohmann::json::object();
  double right = 0, known = 0, unknown = 0;
  for (const Take* held : takes) {
    std::vector<TakeSegments> others;
    for (const Take* t : takes)
      if (t != held) others.push_back(labelled(*t));
    const Library library = buildLibrary(others);
    const std::vector<NamedSegment> named =
        applyLibrary(library, held->context, held->result.segments, held->result.finerSegments);
    const NameScores scores =
        evaluateNames(namedStretches(library, named), held->sequence.truth, libraryNames(library));
    each[held->name] = scores.accuracy;
    right += scores.accuracy;
    known += scores.knownAccuracy;
    unknown += scores.unknownAccuracy;
  }
  const double n = double(takes.size());
  return {{"accuracy", right / n}, {"known_accuracy", known / n}, {"unknown_accuracy", unknown / n}, {"each", each}};
}

nlohmann::json carry(Scenarios& s, const nlohmann::json& entry, const std::string& where) {
  const nlohmann::json& build = entry["build"];
  const fs::path asf = s.data() / requireString(build, "asf", where);
  std::map<std::string, Cut> byPath;
  for (const Cut& cut : cutsOf(build["cuts_csv"], s.data(), where))
    byPath[fs::path(cut.path).lexically_normal().string()] = cut;
  std::vector<TakeSegments> cuts;
  for (const auto& path : build["cuts"]) {
    const std::string full = (s.data() / path.get<std::string>()).lexically_normal().string();
    auto found = byPath.find(full);
    if (found == byPath.end()) throw InputError(where, 0, "no cuts_csv row for cut '" + path.get<std::string>() + "'");
    cuts.push_back(cutTake(found->second, asf));
  }
  std::vector<const Take*> targets;
  for (const auto& name : entry["apply"]) targets.push_back(&s.sequence(name.get<std::string>()));
  // Named accuracy of the whole library.
  const Library library = buildLibrary(cuts);
  double named = 0;
  for (const Take* t : targets) {
    const std::vector<NamedSegment> n = applyLibrary(library, t->context, t->result.segments, t->result.finerSegments);
    named += evaluateNames(namedStretches(library, n), t->sequence.truth, libraryNames(library)).accuracy;
  }
  // Each class left out in turn: how much of it comes out unknown, and how much of the rest.
  std::set<std::string> classes;
  for (const TakeSegments& c : cuts) classes.insert(c.names[0]);
  double leftOutUnknown = 0, leftOutFrames = 0, otherUnknown = 0, otherFrames = 0;
  for (const std::string& left : classes) {
    std::vector<TakeSegments> rest;
    for (const TakeSegments& c : cuts)
      if (c.names[0] != left) rest.push_back(c);
    const Library without = buildLibrary(rest);
    for (const Take* t : targets) {
      const std::vector<NamedSegment> n =
          applyLibrary(without, t->context, t->result.segments, t->result.finerSegments);
      for (const TruthSegment& truth : t->sequence.truth)
        for (const NamedSegment& seg : n) {
          const int shared = std::min(truth.end, seg.end) - std::max(truth.start, seg.start);
          if (shared <= 0) continue;
          const bool isLeft = truth.label == left;
          (isLeft ? leftOutFrames : otherFrames) += shared;
          if (seg.behaviour < 0) (isLeft ? leftOutUnknown : otherUnknown) += shared;
        }
    }
  }
  return {{"named_accuracy", named / double(targets.size())},
          {"nearest_ratio", library.nearestRatio},
          {"loose_ratio", library.looseRatio},
          {"loose_distance", library.looseDistance},
          {"left_out_unknown", leftOutFrames > 0 ? leftOutUnknown / leftOutFrames : 0.0},
          {"others_unknown", otherFrames > 0 ? otherUnknown / otherFrames : 0.0},
          {"cuts", cuts.size()},
          {"classes", classes.size()},
          {"targets", targets.size()}};
}

nlohmann::json speed(Scenarios& s, const nlohmann::json& entry, const std::string& where) {
  const nlohmann::json& build = entry["build"];
  const std::vector<Cut> cuts = cutsOf(build["cuts_csv"], s.data(), where);
  const nlohmann::json& names = build["sequences"];
  if (!names.is_array()) throw InputError(where, 0, "expected \"sequences\": an array of names");
  const auto started = Clock::now();
  std::vector<TakeSegments> parts;
  for (const Cut& cut : cuts)
    parts.push_back(cutTake(cut, fs::path(cut.path).parent_path() / ("HDM_" + cut.actor + ".asf")));
  for (const auto& name : names) {
    Take take;
    take.name = name.get<std::string>();
    take.sequence = s.load(take.name);
    take.context = describeTake(take.sequence.motion);
    parts.push_back(labelled(take));
  }
  const double describedSeconds = secondsSince(started);
  const auto building = Clock::now();
  const Library library = buildLibrary(parts);
  const double buildSeconds = secondsSince(building);
  const double totalSeconds = secondsSince(started);
  // Applying it to one take, against segmenting that take (the median of five each).
  const Take& target = s.sequence(requireString(entry, "apply", where));
  std::vector<double> segmentMs, applyMs;
  for (int run = 0; run < 5; ++run) {
    auto t = Clock::now();
    const SegmentationResult result = segmentMotion(target.sequence.motion, s.params());
    segmentMs.push_back(secondsSince(t) * 1000);
    t = Clock::now();
    const std::vector<NamedSegment> named =
        applyLibrary(library, describeTake(target.sequence.motion), result.segments, result.finerSegments);
    applyMs.push_back(secondsSince(t) * 1000);
  }
  std::sort(segmentMs.begin(), segmentMs.end());
  std::sort(applyMs.begin(), applyMs.end());
  return {{"takes", parts.size()},
          {"behaviours", library.behaviours.size()},
          {"load_and_describe_s", describedSeconds},
          {"build_s", buildSeconds},
          {"total_s", totalSeconds},
          {"apply_to", target.name},
          {"segment_ms", segmentMs[2]},
          {"apply_ms", applyMs[2]},
          {"apply_ratio", applyMs[2] / segmentMs[2]}};
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace

nlohmann::json benchLibrary(const nlohmann::json& manifest, const std::filesystem::path& data,
                            const std::string& manifestPath, const std::string& only) {
  nlohmann::json rows = nlohmann::json::array();
  if (!manifest.contains("library")) return rows;
  Scenarios scenarios(manifest, data, manifestPath);
  for (std::size_t i = 0; i < manifest["library"].size(); ++i) {
    const nlohmann::json& entry = manifest["library"][i];
    const std::string where = manifestPath + " library " + std::to_string(i + 1);
    const std::string name = requireString(entry, "name", where), kind = requireString(entry, "kind", where);
    if (!only.empty() && name != only) continue;
    std::fprintf(stderr, "bench: library %s ...", name.c_str());
    std::fflush(stderr);
    const auto started = Clock::now();
    nlohmann::json row;
    try {
      if (kind == "together")
        row = together(scenarios, entry, where);
      else if (kind == "open_set")
        row = openSet(scenarios, entry, where);
      else if (kind == "carry")
        row = carry(scenarios, entry, where);
      else if (kind == "speed")
        row = speed(scenarios, entry, where);
      else
        throw InputError(where, 0, "unknown library scenario kind '" + kind + "' (together, open_set, carry, speed)");
    } catch (const InputError& error) {
      row = {{"error", error.what()}};
    }
    row["name"] = name;
    row["kind"] = kind;
    std::fprintf(stderr, " %s (%.1f s)\n", row.contains("error") ? row["error"].get<std::string>().c_str() : "done",
                 secondsSince(started));
    rows.push_back(row);
  }
  return rows;
}

std::string libraryMarkdown(const nlohmann::json& rows) {
  if (rows.empty()) return "";
  std::string md =
      "## Behaviour library\n\n"
      "One vocabulary of behaviours over many takes (docs/library.md); each scenario of the manifest's \"library\".\n\n"
      "| library scenario | what is measured | result | bar |\n|---|---|---|---|\n";
  for (const auto& row : rows) {
    const std::string name = row["name"];
    if (row.contains("error")) {
      md += "| " + name + " | failed | " + row["error"].get<std::string>() + " | |\n";
      continue;
    }
    const std::string kind = row["kind"];
    if (kind == "together")
      md += "| " + name + " | the takes segmented together, accuracy with one mapping for all (alone: their mean) | " +
            fixed(row["accuracy"], 3) + " (alone " + fixed(row["alone_accuracy"], 3) + "), k " +
            std::to_string(row["k"].get<int>()) + " of " + std::to_string(row["k_true"].get<int>()) +
            " | >= 0.90, at most 0.03 under alone |\n";
    else if (kind == "open_set")
      md += "| " + name + " | each take named by a library of the others' labels: frames right (known / unknown) | " +
            fixed(row["accuracy"], 3) + " (" + fixed(row["known_accuracy"], 3) + " / " +
            fixed(row["unknown_accuracy"], 3) + ") | >= 0.85 |\n";
    else if (kind == "carry")
      md += "| " + name + " | named accuracy; one class left out: its frames unknown, the others' unknown | " +
            fixed(row["named_accuracy"], 3) + "; " + fixed(100 * row["left_out_unknown"].get<double>(), 0) + " %, " +
            fixed(100 * row["others_unknown"].get<double>(), 0) + " % | >= 0.75; >= 70 %, <= 10 % |\n";
    else if (kind == "speed")
      md += "| " + name + " | a labelled library of " + std::to_string(row["takes"].get<int>()) +
            " takes: load and describe, build; applied to " + row["apply_to"].get<std::string>() +
            " against segmenting it | " + fixed(row["load_and_describe_s"], 2) + " s + " + fixed(row["build_s"], 2) +
            " s; " + fixed(row["apply_ms"], 0) + " ms of " + fixed(row["segment_ms"], 0) + " ms (" +
            fixed(100 * row["apply_ratio"].get<double>(), 0) + " %) | <= 5 s; <= 20 % |\n";
  }
  return md;
}
#else
nlohmann::json benchLibrary(const nlohmann::json&, const std::filesystem::path&, const std::string&,
                            const std::string&) {
  return nlohmann::json::array();
}
std::string libraryMarkdown(const nlohmann::json&) { return ""; }
#endif

}  // namespace motionseg::cli
