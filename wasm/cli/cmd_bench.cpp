// `motionseg bench [--manifest bench/manifest.json] [--data DIR] [--out DIR] [--only NAME]
//                  [--export DIR]`:
// runs the sequences of a manifest through the whole pipeline and scores them against their
// ground truth; writes DIR/results.json and DIR/results.md (generated, never edited).
// --export also writes each sequence as DIR/NAME.bvh + DIR/NAME_labels.csv (e.g. to view the
// joined HDM05 sequences in the web UI).
//
// Manifest (JSON): {"data": DIR relative to the manifest, "params": {flag: value},
//   "sequences": [ENTRY...]}, each ENTRY {"name", "params"?: {...}, "average"?: bool} plus one of
//   "motion" (+ "asf"?) and "labels": a file pair under the data folder;
//   "join": {"asf", "folder", "cuts_csv", "cuts": [file...]}: cuts of one actor played one after
//           the other, each re-aligned to where the previous ended and the pose jump at each
//           seam blended over +-0.25 s (blendSeam); the truth is the cuts;
//   "takes": [{"motion", "asf"?, "labels"}...]: whole annotated takes played one after the
//           other, re-aligned and blended as the cuts are; the truth is theirs, and each seam a
//           cut scored within +-0.5 s (a long take with real labels);
//   "synth": {"seed", "frames"}: the built-in synthetic sample (synth.h) and its truth.
// Data folder: --data, else $MOTIONSEG_DATA, else the manifest's "data".
//
// Each sequence runs in a child process (fork), so its peak memory (ru_maxrss from wait4) is
// its own and not the maximum over the sequences run before it.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "args.h"
#include "motionseg/clips.h"
#include "motionseg/error.h"
#include "motionseg/metrics.h"
#include "motionseg/motion_io.h"
#include "motionseg/report.h"
#include "motionseg/synth.h"
#include "segment_options.h"

namespace motionseg::cli {

#ifdef __EMSCRIPTEN__
// Each sequence is measured in a child process of its own (fork, wait4), which WebAssembly
// does not have.
int commandBench(const Args&) {
  throw InputError("arguments", 0, "bench runs natively: use build/native/motionseg bench (npm run bench)");
}
#else
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct Sequence {
  Motion motion;
  std::vector<TruthSegment> truth;
};

// Appends frames [from, to) of cut to joined. The cut's root is turned about the vertical (Y, as
// in HDM05's ASF/AMC) and moved on the ground plane so that its first frame stands where, and
// faces where, the previous cut's last frame did; heights are kept.
void appendAligned(Motion& joined, const Motion& cut, int from, int to) {
  constexpr int kVerticalY = 1;
  const std::size_t J = cut.joints.size();
  const int first = joined.frameCount;
  joined.rotations.insert(joined.rotations.end(), cut.rotations.begin() + std::ptrdiff_t(from * J),
                          cut.rotations.begin() + std::ptrdiff_t(to * J));
  joined.translations.insert(joined.translations.end(), cut.translations.begin() + std::ptrdiff_t(from * J),
                             cut.translations.begin() + std::ptrdiff_t(to * J));
  joined.frameCount += to - from;
  if (first > 0)
    placeRoot(joined, first, joined.frameCount, joined.translation(first - 1, 0),
              rootFacing(joined.rotation(first - 1, 0), kVerticalY), kVerticalY);
}

// Seconds over which blendSeam spreads the pose jump at a seam, on each side.
// Two cuts of one actor never end and start in the same pose: where the joined sequence
// jumps from one to the other, the 12 key joints turn by 0.9-3.1 rad together (norm) in one
// frame, which the features read as 100-380 rad/s (the joins' median is 5.5 rad/s, the 99th
// percentile 24), and the root height jumps by up to 8 heights/s. A real capture never jumps
// like that, and the spike, a fifth of a second wide after the +-0.1 s smoothing, marks every
// true cut for free. A quarter second each side is a quick transition: the jump spread over it
// with a smoothstep adds at most ~9 rad/s, within the cuts' own range.
constexpr double kSeamBlendSeconds = 0.25;

// Joins the two sides of the seam before frame `seam` smoothly, as displacement blending
// (motion warping, Witkin & Popovic 1995) does: every joint's rotation and translation is
// offset towards the midpoint of the two seam poses, fully at the seam (whose two frames then
// hold one pose, as the root's ground position already did) and fading out with a smoothstep
// over `before` frames of the earlier cut and `after` of the later one. Frame counts, and so
// the truth, are unchanged.
void blendSeam(Motion& joined, int seam, int before, int after) {
  const std::size_t J = joined.joints.size();
  const int a = seam - 1;  // last frame of the earlier cut
  for (std::size_t j = 0; j < J; ++j) {
    const Eigen::Quaterniond qa = joined.rotation(a, int(j)), qb = joined.rotation(seam, int(j));
    const Eigen::Quaterniond mid = qa.slerp(0.5, qb);
    const Eigen::Quaterniond toMidA = (mid * qa.inverse()).normalized(), toMidB = (mid * qb.inverse()).normalized();
    const Eigen::Vector3d ta = joined.translation(a, int(j)), tb = joined.translation(seam, int(j));
    const Eigen::Vector3d shiftA = 0.5 * (tb - ta), shiftB = 0.5 * (ta - tb);
    auto ease = [](double x) { return x * x * (3 - 2 * x); };  // 1 at the seam, 0 at the far end
    for (int i = 0; i < before; ++i) {
      const double w = ease(double(before - i) / before);
      const std::size_t at = std::size_t(a - i) * J + j;
      joined.rotations[at] = (Eigen::Quaterniond::Identity().slerp(w, toMidA) * joined.rotations[at]).normalized();
      joined.translations[at] += w * shiftA;
    }
    for (int i = 0; i < after; ++i) {
      const double w = ease(double(after - i) / after);
      const std::size_t at = std::size_t(seam + i) * J + j;
      joined.rotations[at] = (Eigen::Quaterniond::Identity().slerp(w, toMidB) * joined.rotations[at]).normalized();
      joined.translations[at] += w * shiftB;
    }
  }
}

// Plays parts (single-action cuts, or whole annotated takes) one after another: each part is
// re-aligned to where the previous one ended (appendAligned), its truth moves with it, and the
// pose jump at every seam is blended (blendSeam).
class Joiner {
 public:
  // Appends frames [from, to) of part, whose truth (in the part's own frames, inside [from, to))
  // is shifted to the joined frames. A seam is a cut without a transition range (scored within
  // +-0.5 s), unless the behaviour goes on across it: then the two truth segments are one.
  void append(const Motion& part, int from, int to, std::vector<TruthSegment> truth, const std::string& path) {
    const int start = sequence_.motion.frameCount, shift = start - from;
    if (parts_.empty()) {
      // The first part as it stands; a clip carries no file text, and the join is no file's.
      sequence_.motion = extractClip(part, from, to, /*inPlace=*/false);
    } else if (part.joints.size() != sequence_.motion.joints.size() || part.fps != sequence_.motion.fps) {
      throw InputError(path, 0, "skeleton or frame rate differs from the parts before it");
    } else {
      appendAligned(sequence_.motion, part, from, to);
    }
    parts_.push_back({start, sequence_.motion.frameCount});
    std::vector<TruthSegment>& joined = sequence_.truth;
    for (TruthSegment t : truth) {
      t.start += shift;
      t.end += shift;
      if (t.endCutLo >= 0 && t.endCutHi >= 0) {
        t.endCutLo += shift;
        t.endCutHi += shift;
      }
      if (!joined.empty() && joined.back().end == start) {
        joined.back().endCutLo = joined.back().endCutHi = -1;
        if (joined.back().label == t.label) {
          joined.back().end = t.end;
          joined.back().endCutLo = t.endCutLo;
          joined.back().endCutHi = t.endCutHi;
          continue;
        }
      }
      joined.push_back(t);
    }
  }

  Sequence finish() && {
    // Each side blends over at most a third of its part, so a short cut keeps its own middle.
    const int blend = int(std::lround(kSeamBlendSeconds * sequence_.motion.fps));
    for (std::size_t i = 1; i < parts_.size(); ++i) {
      const auto [leftStart, leftEnd] = parts_[i - 1];
      const auto [rightStart, rightEnd] = parts_[i];
      blendSeam(sequence_.motion, rightStart, std::min(blend, (leftEnd - leftStart) / 3),
                std::min(blend, (rightEnd - rightStart) / 3));
    }
    return std::move(sequence_);
  }

 private:
  Sequence sequence_;
  std::vector<std::pair<int, int>> parts_;  // joined frames [start, end) of each part
};

std::string requireString(const nlohmann::json& object, const char* key, const std::string& where) {
  if (!object.contains(key) || !object[key].is_string())
    throw InputError(where, 0, std::string("expected a string \"") + key + "\"");
  return object[key].get<std::string>();
}

// {"motion", "asf"?, "labels"}: a file pair under the data folder and its truth.
Sequence loadAnnotated(const nlohmann::json& entry, const fs::path& data, const std::string& where) {
  const std::string motion = (data / requireString(entry, "motion", where)).string();
  const std::string asf = entry.contains("asf") ? (data / requireString(entry, "asf", where)).string() : "";
  const std::string labels = (data / requireString(entry, "labels", where)).string();
  Sequence sequence;
  sequence.truth = parseLabelsCsv(readFile(labels), labels);
  sequence.motion = loadMotionFiles(motion, asf);
  requireLabelsCoverMotion(sequence.truth, labels, sequence.motion.frameCount, motion);
  return sequence;
}

Sequence joinCuts(const nlohmann::json& join, const fs::path& data, const std::string& where) {
  const fs::path folder = data / requireString(join, "folder", where);
  const std::string csvPath = (data / requireString(join, "cuts_csv", where)).string();
  const std::string asfPath = (data / requireString(join, "asf", where)).string();
  if (!join.contains("cuts") || !join["cuts"].is_array() || join["cuts"].size() < 2)
    throw InputError(where, 0, "expected \"cuts\": an array of at least two AMC file names");

  // cuts_labels.csv: file,actor,label,frames,start_frame,end_frame,origin_folder
  struct CutInfo {
    std::string actor, label;
    int start = 0, end = 0;
  };
  std::map<std::string, CutInfo> cuts;
  {
    const std::string text = readFile(csvPath);
    std::size_t position = 0;
    int line = 0;
    while (position < text.size()) {
      std::size_t newline = text.find('\n', position);
      if (newline == std::string::npos) newline = text.size();
      std::string row = text.substr(position, newline - position);
      position = newline + 1;
      ++line;
      if (!row.empty() && row.back() == '\r') row.pop_back();
      if (line == 1 || row.empty()) continue;
      const std::vector<std::string> fields = splitCsvLine(row, csvPath, line);
      if (fields.size() < 6) throw InputError(csvPath, line, "expected file,actor,label,frames,start_frame,end_frame");
      CutInfo info{fields[1], fields[2], std::atoi(fields[4].c_str()), std::atoi(fields[5].c_str())};
      if (info.start < 1 || info.end < info.start)
        throw InputError(csvPath, line, "expected 1 <= start_frame <= end_frame");
      cuts[fields[0]] = info;
    }
  }

  const AsfHandle asf = parseAsf(readFile(asfPath), asfPath);
  Joiner joiner;
  std::string actor;
  for (const auto& entry : join["cuts"]) {
    if (!entry.is_string()) throw InputError(where, 0, "expected cut file names as strings");
    const std::string name = entry.get<std::string>();
    auto info = cuts.find(name);
    if (info == cuts.end()) throw InputError(csvPath, 0, "no row for cut '" + name + "'");
    if (actor.empty()) actor = info->second.actor;
    if (info->second.actor != actor)
      throw InputError(where, 0, "cut '" + name + "' is by actor " + info->second.actor +
                                     ", the others by " + actor + ": one actor per sequence");
    const std::string path = (folder / name).string();
    const Motion cut = parseAmc(asf, readFile(path), path);
    if (cut.frameCount < info->second.end)
      throw InputError(path, 0, "has " + std::to_string(cut.frameCount) + " frames, cuts_labels.csv says " +
                                    std::to_string(info->second.end));
    const int from = info->second.start - 1, to = info->second.end;
    joiner.append(cut, from, to, {{from, to, info->second.label, -1, -1}}, path);
  }
  return std::move(joiner).finish();
}

// Whole annotated takes played one after another: a long take with real labels.
Sequence joinTakes(const nlohmann::json& takes, const fs::path& data, const std::string& where) {
  if (!takes.is_array() || takes.size() < 2)
    throw InputError(where, 0, "expected \"takes\": an array of at least two {motion, asf?, labels}");
  Joiner joiner;
  for (const auto& take : takes) {
    if (!take.is_object()) throw InputError(where, 0, "expected each take as {motion, asf?, labels}");
    Sequence one = loadAnnotated(take, data, where);
    joiner.append(one.motion, 0, one.motion.frameCount, std::move(one.truth), one.motion.messageName());
  }
  return std::move(joiner).finish();
}

Sequence loadSequence(const nlohmann::json& entry, const fs::path& data, const std::string& where,
                      double& parseMs) {
  const auto started = Clock::now();
  Sequence sequence;
  if (entry.contains("join")) {
    sequence = joinCuts(entry["join"], data, where);
    sequence.motion.sourceName = requireString(entry, "name", where);
  } else if (entry.contains("synth")) {
    const nlohmann::json& synth = entry["synth"];
    SynthOptions options;
    options.seed = synth.value("seed", uint64_t(1));
    options.frames = synth.value("frames", 0);
    SynthSample sample = synthesize(options);
    sequence.motion = std::move(sample.motion);
    sequence.truth = std::move(sample.truth);
  } else if (entry.contains("takes")) {
    sequence = joinTakes(entry["takes"], data, where);
    sequence.motion.sourceName = requireString(entry, "name", where);
  } else {
    sequence = loadAnnotated(entry, data, where);
  }
  parseMs = msSince(started);
  return sequence;
}

// Runs one manifest entry (in the child process).
nlohmann::json runSequence(const nlohmann::json& entry, const nlohmann::json& baseParams, const fs::path& data,
                           const std::string& where, const std::string& exportDir) {
  nlohmann::json paramsJson = baseParams;
  if (entry.contains("params")) {
    if (!entry["params"].is_object()) throw InputError(where, 0, "expected \"params\" to be an object");
    for (auto it = entry["params"].begin(); it != entry["params"].end(); ++it) paramsJson[it.key()] = it.value();
  }
  const SegmentationParams params = paramsFromJson(paramsJson);
  double parseMs = 0;
  const Sequence sequence = loadSequence(entry, data, where, parseMs);
  if (!exportDir.empty()) {
    const std::string name = requireString(entry, "name", where);
    const fs::path bvh = fs::path(exportDir) / (name + ".bvh"), csv = fs::path(exportDir) / (name + "_labels.csv");
    writeTextFile(bvh.string(), writeBvh(sequence.motion));
    writeTextFile(csv.string(), writeLabelsCsv(sequence.truth));
  }
  const SegmentationResult result = segmentMotion(sequence.motion, params);
  const Scores final = evaluate(result.segments, sequence.truth, result.frames, result.fps);
  const Scores initial = evaluate(result.initialSegments, sequence.truth, result.frames, result.fps);
  const Scores aca = evaluate(result.acaSegments, sequence.truth, result.frames, result.fps);
  return {{"frames", result.frames},
          {"reduced_frames", result.reducedStart.size()},
          {"fps", result.fps},
          {"final", scoresJson(final)},
          {"initial", scoresJson(initial)},
          {"aca", scoresJson(aca)},
          {"aca_iterations", result.energy.empty() ? 0 : int(result.energy.size()) - 1},
          {"params", paramsToJson(result.params)},
          {"timings_ms", timingsJson(result, parseMs)}};
}

// fork, run, collect the child's JSON through a pipe and its peak memory through wait4.
nlohmann::json runInChild(const nlohmann::json& entry, const nlohmann::json& baseParams, const fs::path& data,
                          const std::string& where, const std::string& exportDir) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    close(fds[0]);
    nlohmann::json out;
    try {
      out = runSequence(entry, baseParams, data, where, exportDir);
    } catch (const InputError& error) {
      out = {{"error", error.what()}};
    } catch (const std::bad_alloc&) {
      out = {{"error", "out of memory"}};
    } catch (const std::exception& error) {
      out = {{"error", std::string("internal error: ") + error.what()}};
    }
    const std::string text = out.dump();
    std::size_t written = 0;
    while (written < text.size()) {
      ssize_t n = write(fds[1], text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += std::size_t(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[65536];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) text.append(buffer, std::size_t(n));
  close(fds[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  nlohmann::json out;
  if (!WIFEXITED(status) || text.empty())
    out = {{"error", "the child process died (signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0) + ")"}};
  else
    out = nlohmann::json::parse(text);
  out["peak_rss_mb"] = double(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  // CPU time of the child: unlike the wall-clock stage times, not inflated by a busy machine.
  out["cpu_s"] = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return out;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Seconds with two decimals; a dash for null (no reported cut to measure).
std::string seconds(const nlohmann::json& value) { return value.is_null() ? "–" : fixed(value, 2); }

std::string markdown(const nlohmann::json& report) {
  std::string md = "# motionseg bench\n\n";
  md += "Generated by `motionseg bench` on " + report["date"].get<std::string>() + " from `" +
        report["manifest"].get<std::string>() + "`. Do not edit: run the bench again.\n\n";
  md += "Accuracy, precision and recall as in metrics.h (Hungarian-matched frame accuracy; cuts within "
        "the truth's transition range, else within 0.5 s). Cut error: the median over the true cuts of "
        "the distance to the nearest reported cut, in seconds, whatever the windows (the average row: "
        "the median over all true cuts of the sequences in the average). Final = after ACA, initial = CFSFDP. "
        "Times are wall-clock per stage; CPU s is the child process's user + system time. "
        "Peak memory: " + report["peak_memory"].get<std::string>() + ".\n\n";
  md += "| sequence | frames | reduced | k found / true | accuracy | precision | recall | cut error s | initial acc. | "
        "initial prec. | initial rec. | parse ms | features ms | cfsfdp ms | aca ms | total ms | CPU s | peak MB |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& row : report["sequences"]) {
    const std::string name = row["name"].get<std::string>() + (row["average"].get<bool>() ? "" : " (*)");
    if (row.contains("error")) {
      md += "| " + name + " | error: " + row["error"].get<std::string>() + " |||||||||||||||||\n";
      continue;
    }
    const auto& f = row["final"];
    const auto& i = row["initial"];
    const auto& t = row["timings_ms"];
    md += "| " + name + " | " + std::to_string(row["frames"].get<int>()) + " | " +
          std::to_string(row["reduced_frames"].get<int>()) + " | " + std::to_string(f["k"].get<int>()) + " / " +
          std::to_string(f["k_true"].get<int>()) + " | " + fixed(f["accuracy"], 3) + " | " +
          fixed(f["precision"], 3) + " | " + fixed(f["recall"], 3) + " | " + seconds(f["median_cut_error_s"]) +
          " | " + fixed(i["accuracy"], 3) + " | " +
          fixed(i["precision"], 3) + " | " + fixed(i["recall"], 3) + " | " + fixed(t["parse"], 0) + " | " +
          fixed(t["features"], 0) + " | " + fixed(t["cfsfdp"], 0) + " | " + fixed(t["aca"], 0) + " | " +
          fixed(t["total"], 0) + " | " + fixed(row["cpu_s"], 2) + " | " + fixed(row["peak_rss_mb"], 0) + " |\n";
  }
  const auto& a = report["average"];
  if (a["sequences"].get<int>() > 0) {
    md += "| **average** (" + std::to_string(a["sequences"].get<int>()) + ") | | | | **" +
          fixed(a["accuracy"], 3) + "** | **" + fixed(a["precision"], 3) + "** | **" + fixed(a["recall"], 3) +
          "** | **" + seconds(a["final_cut_error_s"]) + "** | " + fixed(a["initial_accuracy"], 3) + " | " +
          fixed(a["initial_precision"], 3) + " | " + fixed(a["initial_recall"], 3) + " | | | | " +
          fixed(a["aca_ms"], 0) + " | " + fixed(a["total_ms"], 0) + " | | |\n";
  }
  md += "\n(*) not in the average.\n";
  if (a["sequences"].get<int>() > 0) {
    md += "\nStage by stage, average of the " + std::to_string(a["sequences"].get<int>()) +
          " sequences: what each stage of the pipeline adds (the refinement is not in the paper).\n\n";
    md += "| stage | accuracy | precision | recall | cut error s |\n|---|---:|---:|---:|---:|\n";
    md += "| CFSFDP (initial) | " + fixed(a["initial_accuracy"], 3) + " | " + fixed(a["initial_precision"], 3) +
          " | " + fixed(a["initial_recall"], 3) + " | " + seconds(a["initial_cut_error_s"]) + " |\n";
    md += "| ACA | " + fixed(a["aca_accuracy"], 3) + " | " + fixed(a["aca_precision"], 3) + " | " +
          fixed(a["aca_recall"], 3) + " | " + seconds(a["aca_cut_error_s"]) + " |\n";
    md += "| ACA + cut refinement (final) | " + fixed(a["accuracy"], 3) + " | " + fixed(a["precision"], 3) +
          " | " + fixed(a["recall"], 3) + " | " + seconds(a["final_cut_error_s"]) + " |\n";
  }
  const auto& ablation = report["ablation"];
  if (ablation.contains("averaged")) {
    const auto& in = ablation["averaged"];
    const bool others = ablation.contains("others");
    md += "\nWhat each of motionseg's additions brings: final results with that one left out (`--without NAME`, "
          "pipeline.h Additions), averaged over the " + std::to_string(in["sequences"].get<int>()) + " sequences of the average" +
          (others ? " and, apart, over the " + std::to_string(ablation["others"]["sequences"].get<int>()) + " others (*)" : "") +
          ".\n\n";
    md += std::string("| left out | accuracy | precision | recall | accuracy change |") +
          (others ? " (*) accuracy | (*) change |\n|---|---:|---:|---:|---:|---:|---:|\n" : "\n|---|---:|---:|---:|---:|\n");
    auto change = [](double value, double from) {
      char text[32];
      std::snprintf(text, sizeof text, "%+.3f", value - from);
      return std::string(text);
    };
    auto line = [&](const std::string& what, const char* group, const char* name) {
      auto pick = [&](const nlohmann::json& set) -> const nlohmann::json& { return name ? set[group][name] : set[group]; };
      const auto& s = pick(in);
      md += "| " + what + " | " + fixed(s["accuracy"], 3) + " | " + fixed(s["precision"], 3) + " | " + fixed(s["recall"], 3) +
            " | " + change(s["accuracy"], in["all"]["accuracy"]) + " |";
      if (others) {
        const auto& o = ablation["others"];
        md += " " + fixed(pick(o)["accuracy"], 3) + " | " + change(pick(o)["accuracy"], o["all"]["accuracy"]) + " |";
      }
      md += "\n";
    };
    line("nothing (motionseg)", "all", nullptr);
    for (const std::string& addition : additionNames()) line("`" + addition + "`", "without", addition.c_str());
    line("all (the paper as published)", "none", nullptr);
  }
  md += "\nThe paper as published (`--method paper`: CFSFDP on the frame features, Eq. 7 on linear weights, "
        "ACA, none of motionseg's additions; pipeline.h Additions) against motionseg, final results.\n\n";
  md += "| sequence | paper k | paper accuracy | paper precision | paper recall | paper cut error s | motionseg k | "
        "accuracy | precision | recall | cut error s |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& row : report["sequences"]) {
    if (row.contains("error")) continue;
    const auto& p = row["paper"];
    const auto& f = row["final"];
    md += "| " + row["name"].get<std::string>() + (row["average"].get<bool>() ? "" : " (*)") + " | " +
          std::to_string(p["k"].get<int>()) + " / " + std::to_string(p["k_true"].get<int>()) + " | " +
          fixed(p["accuracy"], 3) + " | " + fixed(p["precision"], 3) + " | " + fixed(p["recall"], 3) + " | " +
          seconds(p["median_cut_error_s"]) + " | " + std::to_string(f["k"].get<int>()) + " / " +
          std::to_string(f["k_true"].get<int>()) + " | " + fixed(f["accuracy"], 3) + " | " +
          fixed(f["precision"], 3) + " | " + fixed(f["recall"], 3) + " | " + seconds(f["median_cut_error_s"]) + " |\n";
  }
  if (a["sequences"].get<int>() > 0 && ablation.contains("averaged")) {
    const auto& paper = ablation["averaged"]["none"];
    md += "| **average** (" + std::to_string(a["sequences"].get<int>()) + ") | | " + fixed(paper["accuracy"], 3) +
          " | " + fixed(paper["precision"], 3) + " | " + fixed(paper["recall"], 3) + " | " +
          seconds(a["paper_cut_error_s"]) + " | | " + fixed(a["accuracy"], 3) + " | " + fixed(a["precision"], 3) +
          " | " + fixed(a["recall"], 3) + " | " + seconds(a["final_cut_error_s"]) + " |\n";
  }
  return md;
}

}  // namespace

int commandBench(const Args& args) {
  if (args.has("help")) {
    std::puts("usage: motionseg bench [--manifest bench/manifest.json] [--data DIR] [--out DIR] [--only NAME]\n"
              "                       [--export DIR]");
    return 0;
  }
  const std::string manifestPath = args.get("manifest", "bench/manifest.json");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(readFile(manifestPath));
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(manifestPath, 0, std::string("expected JSON: ") + error.what());
  }
  if (!manifest.is_object() || !manifest.contains("sequences") || !manifest["sequences"].is_array())
    throw InputError(manifestPath, 0, "expected an object with a \"sequences\" array");
  const fs::path manifestDir = fs::absolute(fs::path(manifestPath)).parent_path();
  fs::path data;
  if (args.has("data")) data = args.get("data");
  else if (const char* env = std::getenv("MOTIONSEG_DATA")) data = env;
  else data = manifestDir / manifest.value("data", std::string("../../shared/data"));
  data = data.lexically_normal();
  const fs::path out = args.has("out") ? fs::path(args.get("out")) : manifestDir / "results";
  const nlohmann::json baseParams = manifest.value("params", nlohmann::json::object());
  paramsFromJson(baseParams);  // fail now, not in every child
  const std::string only = args.get("only");
  const std::string exportDir = args.get("export");
  if (!exportDir.empty()) {
    std::error_code error;
    fs::create_directories(exportDir, error);
    if (error) throw InputError(exportDir, 0, "cannot create the export folder: " + error.message());
  }

  nlohmann::json rows = nlohmann::json::array();
  // The values averaged over the sequences: their key in "average" and their place in a row.
  struct Averaged {
    const char* key;
    const char* group;
    const char* field;
  };
  constexpr Averaged kAveraged[] = {
      {"accuracy", "final", "accuracy"},          {"precision", "final", "precision"},
      {"recall", "final", "recall"},              {"initial_accuracy", "initial", "accuracy"},
      {"initial_precision", "initial", "precision"}, {"initial_recall", "initial", "recall"},
      {"aca_accuracy", "aca", "accuracy"},        {"aca_precision", "aca", "precision"},
      {"aca_recall", "aca", "recall"},            {"aca_ms", "timings_ms", "aca"},
      {"total_ms", "timings_ms", "total"}};
  std::vector<double> sums(std::size(kAveraged), 0.0);
  // Sums of the final accuracy, precision and recall: motionseg's, the paper's, and with each
  // addition left out.
  constexpr const char* kMetrics[] = {"accuracy", "precision", "recall"};
  using Metrics = std::array<double, std::size(kMetrics)>;
  struct Ablation {
    int sequences = 0;
    Metrics all{}, paper{};
    std::map<std::string, Metrics> without;
  } averagedAblation, otherAblation;
  int averaged = 0;
  // Every true cut's distance to the nearest reported cut, in seconds, per stage, pooled over the
  // sequences of the average: their median is the average row's cut error.
  constexpr const char* kStages[] = {"initial", "aca", "final", "paper"};
  std::map<std::string, std::vector<double>> cutErrors;
  for (std::size_t index = 0; index < manifest["sequences"].size(); ++index) {
    const nlohmann::json& entry = manifest["sequences"][index];
    const std::string where = manifestPath + " sequence " + std::to_string(index + 1);
    const std::string name = requireString(entry, "name", where);
    if (!only.empty() && name != only) continue;
    std::fprintf(stderr, "bench: %s ...", name.c_str());
    std::fflush(stderr);
    const auto started = Clock::now();
    nlohmann::json row = runInChild(entry, baseParams, data, where, exportDir);
    // Variants of the same sequence, each in a child of its own so that the times and the memory
    // above are motionseg's alone: the paper as published and motionseg with one addition left
    // out. Their final scores.
    auto variant = [&](const char* key, const std::string& value) -> nlohmann::json {
      nlohmann::json params = baseParams;
      params[key] = value;
      const nlohmann::json run = runInChild(entry, params, data, where, "");
      if (!row.contains("error") && run.contains("error"))
        row["error"] = std::string(key) + " " + value + ": " + run["error"].get<std::string>();
      return run.contains("final") ? run["final"] : nlohmann::json();
    };
    if (!row.contains("error")) {
      row["paper"] = variant("method", "paper");
      row["without"] = nlohmann::json::object();
      for (const std::string& addition : additionNames()) row["without"][addition] = variant("without", addition);
    }
    row["name"] = name;
    row["average"] = entry.value("average", true) && !row.contains("error");
    if (row.contains("error")) {
      std::fprintf(stderr, " %s\n", row["error"].get<std::string>().c_str());
    } else {
      std::fprintf(stderr, " accuracy %.3f, precision %.3f, recall %.3f, k %d/%d (paper: %.3f, k %d), %.2f s, %.0f MB\n",
                   row["final"]["accuracy"].get<double>(), row["final"]["precision"].get<double>(),
                   row["final"]["recall"].get<double>(), row["final"]["k"].get<int>(),
                   row["final"]["k_true"].get<int>(), row["paper"]["accuracy"].get<double>(),
                   row["paper"]["k"].get<int>(), msSince(started) / 1000.0, row["peak_rss_mb"].get<double>());
    }
    if (row["average"].get<bool>()) {
      ++averaged;
      for (std::size_t i = 0; i < sums.size(); ++i)
        sums[i] += row[kAveraged[i].group][kAveraged[i].field].get<double>();
      for (const char* stage : kStages)
        for (const auto& offset : row[stage]["true_cut_offsets"])
          cutErrors[stage].push_back(std::abs(offset.get<int>()) / row["fps"].get<double>());
    }
    if (!row.contains("error")) {
      // The ablation is averaged over the sequences of the average and, apart, over the others.
      Ablation& ablation = row["average"].get<bool>() ? averagedAblation : otherAblation;
      ++ablation.sequences;
      for (std::size_t m = 0; m < std::size(kMetrics); ++m) {
        ablation.all[m] += row["final"][kMetrics[m]].get<double>();
        ablation.paper[m] += row["paper"][kMetrics[m]].get<double>();
        for (const std::string& addition : additionNames())
          ablation.without[addition][m] += row["without"][addition][kMetrics[m]].get<double>();
      }
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError("arguments", 0, "no sequence named '" + only + "' in " + manifestPath);

  const double d = averaged > 0 ? averaged : 1;
  nlohmann::json average = {{"sequences", averaged}};
  for (std::size_t i = 0; i < sums.size(); ++i) average[kAveraged[i].key] = sums[i] / d;
  for (const char* stage : kStages) {
    const double error = median(cutErrors[stage]);
    average[std::string(stage) + "_cut_error_s"] = error >= 0 ? nlohmann::json(error) : nlohmann::json();
  }
  auto ablationJson = [&](const Ablation& ablation) {
    auto means = [&](const Metrics& sums) {
      nlohmann::json out = nlohmann::json::object();
      for (std::size_t m = 0; m < std::size(kMetrics); ++m) out[kMetrics[m]] = sums[m] / ablation.sequences;
      return out;
    };
    nlohmann::json out = {{"sequences", ablation.sequences}, {"all", means(ablation.all)}, {"none", means(ablation.paper)}};
    for (const auto& [addition, sums] : ablation.without) out["without"][addition] = means(sums);
    return out;
  };
  nlohmann::json ablation = nlohmann::json::object();
  if (averagedAblation.sequences > 0) ablation["averaged"] = ablationJson(averagedAblation);
  if (otherAblation.sequences > 0) ablation["others"] = ablationJson(otherAblation);
  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  nlohmann::json report = {
      {"generated_by", "motionseg bench"},
      {"date", date},
      {"manifest", manifestPath},
      {"data", data.string()},
      {"peak_memory", "ru_maxrss of a child process that runs only that sequence (load, pipeline, scoring)"},
      {"sequences", rows},
      {"average", average},
      {"ablation", ablation}};
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw InputError(out.string(), 0, "cannot create the output folder: " + error.message());
  const std::string jsonPath = (out / "results.json").string(), mdPath = (out / "results.md").string();
  std::ofstream(jsonPath) << report.dump(2) << "\n";
  std::ofstream(mdPath) << markdown(report);
  if (!fs::exists(jsonPath) || !fs::exists(mdPath)) throw InputError(out.string(), 0, "cannot write the results");
  std::printf("%s\n", nlohmann::json({{"results", jsonPath}, {"table", mdPath}, {"average", report["average"]}}).dump().c_str());
  return 0;
}

#endif  // __EMSCRIPTEN__

}  // namespace motionseg::cli
