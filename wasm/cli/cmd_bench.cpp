// `motionseg bench [--manifest bench/manifest.json] [--data DIR] [--out DIR] [--only NAME]
//                  [--group NAME] [--quick] [--export DIR]`:
// runs the sequences of a manifest through the whole pipeline and scores them against their
// ground truth; writes DIR/results.json and DIR/results.md (generated, never edited).
// --quick leaves out the variants (the paper as published, each addition left out): the scores
// alone, for trying a change. --export also writes each sequence as DIR/NAME.bvh +
// DIR/NAME_labels.csv (e.g. to view the joined HDM05 sequences in the web UI).
//
// Manifest (JSON): {"data": DIR relative to the manifest, "params": {flag: value},
//   "development": [GROUP...], "sequences": [ENTRY...]}, each ENTRY {"name", "group"?,
//   "params"?: {...}} plus one of
//   "motion" (+ "asf"?) and "labels": a file pair under the data folder;
//   "join": {"asf", "cuts_csv": CSV or [CSV...], "cuts": [file...], "seams"?: "crossfade"|"hard"}:
//           cuts of one actor played one after the other. "crossfade" (the default): each cut
//           overlaps the end of the one before for 0.3-0.6 s (drawn per seam from the entry's
//           "seed"), aligned to it in position and heading, the poses cross-faded (appendCrossFaded), so
//           that no frame jumps, as in a continuous capture; the true cut is the middle of the
//           cross-fade and its transition range the cross-fade. "hard": each cut re-aligned to
//           where the previous ended and played as it is, the pose jumping at the seam (a
//           splice, splices.h), the seam a cut scored within +-0.5 s. The truth is the cuts; cut
//           files are under the data folder, each CSV row
//           (file,actor,label,frames,start_frame,end_frame) names one by its file name;
//   "takes": [{"motion", "asf"?, "labels"}...]: whole annotated takes played one after the
//           other, re-aligned and blended; the truth is theirs, and each seam a cut scored
//           within +-0.5 s (a long take with real labels);
//   "synth": {"seed", "frames"}: the built-in synthetic sample (synth.h) and its truth.
// "tempo"?: a number in [0.25, 4] that the sequence's frame rate is multiplied by, so its motion
//   plays that many times faster (0.8: a slower performer), its frames and truth as they are.
// Every sequence belongs to a group ("other" when it names none); the scores are averaged per
// group and over the groups listed in "development" together.
// Data folder: --data, else $MOTIONSEG_DATA, else the manifest's "data".
//
// Each sequence runs in a child process (fork), so its peak memory (ru_maxrss from wait4) is
// its own and not the maximum over the sequences run before it.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "args.h"
#include "bench_library.h"
#include "bench_sequences.h"
#include "children.h"
#include "manifest.h"
#include "motionseg/clips/clips.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/bvh_writer.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"
#include "motionseg/synth/synth.h"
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

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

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

// The cross-fade of a smooth seam lasts from kCrossFadeSeconds[0] to [1], drawn per seam: a
// quick to an unhurried change from one action to the next. Held to a third of either cut, so
// a short cut keeps its own middle.
constexpr double kCrossFadeSeconds[2] = {0.3, 0.6};

// mulberry32, as scripts/draw-joins.mjs draws the joins: uniform in [0, 1), the same numbers on
// every platform.
class SeamRandom {
 public:
  explicit SeamRandom(std::uint32_t seed) : state_(seed) {}
  double next() {
    state_ += 0x6d2b79f5u;
    std::uint32_t t = state_;
    t = (t ^ (t >> 15)) * (t | 1u);
    t ^= t + (t ^ (t >> 7)) * (t | 61u);
    return double(t ^ (t >> 14)) / 4294967296.0;
  }

 private:
  std::uint32_t state_;
};

// Frames [from, to) of cut cross-faded into the last `overlap` frames of joined and played on
// from there: the cut's root turned and moved so that its first frame stands where, and faces
// where, joined's first frame of the overlap does (as appendAligned); over the overlap every
// joint turned and its translation interpolated from the earlier motion to the cut's, by a
// smoothstep weight, so that nothing jumps.
void appendCrossFaded(Motion& joined, const Motion& cut, int from, int to, int overlap) {
  constexpr int kVerticalY = 1;
  Motion next = extractClip(cut, from, to, /*inPlace=*/false);
  const int s = joined.frameCount - overlap;
  placeRoot(next, 0, next.frameCount, joined.translation(s, 0), rootFacing(joined.rotation(s, 0), kVerticalY),
            kVerticalY);
  const std::size_t J = joined.joints.size();
  // Each joint turns from the earlier pose a towards the later one b by the fraction w of the
  // turn r = a^-1 b between them. Per frame the shorter of r's two arcs flips where the two poses
  // of a joint pass half a turn apart, a jump in one frame; so r's sign is kept continuous from
  // frame to frame instead (the shorter arc at the fade's first frame) and its angle in [0, 2 pi).
  std::vector<Eigen::Quaterniond> turn(J);
  for (int i = 0; i < overlap; ++i) {
    const double x = double(i + 1) / (overlap + 1), w = x * x * (3 - 2 * x);
    for (std::size_t j = 0; j < J; ++j) {
      const std::size_t at = std::size_t(s + i) * J + j, own = std::size_t(i) * J + j;
      const Eigen::Quaterniond a = joined.rotations[at];
      Eigen::Quaterniond r = (a.conjugate() * next.rotations[own]).normalized();
      const bool flip = i == 0 ? r.w() < 0 : r.dot(turn[j]) < 0;
      if (flip) r.coeffs() = -r.coeffs();
      turn[j] = r;
      const double half = std::atan2(r.vec().norm(), r.w());  // half the angle, in [0, pi]
      const Eigen::Vector3d axis =
          r.vec().norm() > 1e-12 ? Eigen::Vector3d(r.vec().normalized()) : Eigen::Vector3d::UnitX();
      Eigen::Quaterniond part;
      part.w() = std::cos(w * half);
      part.vec() = std::sin(w * half) * axis;
      joined.rotations[at] = (a * part).normalized();
      joined.translations[at] = (1 - w) * joined.translations[at] + w * next.translations[own];
    }
  }
  joined.rotations.insert(joined.rotations.end(), next.rotations.begin() + std::ptrdiff_t(overlap * J),
                          next.rotations.end());
  joined.translations.insert(joined.translations.end(), next.translations.begin() + std::ptrdiff_t(overlap * J),
                             next.translations.end());
  joined.frameCount += next.frameCount - overlap;
}

// Plays parts (single-action cuts, or whole annotated takes) one after another: each part is
// re-aligned to where the previous one ended (appendAligned), or cross-faded into its end
// (appendCrossFaded), its truth moves with it, and the pose jump at every hard seam may be
// blended (blendSeam).
class Joiner {
 public:
  // Appends frames [from, to) of part, whose truth (in the part's own frames, inside [from, to))
  // is shifted to the joined frames. overlapSeconds > 0: cross-faded into the end of the parts
  // before over that long (at most a third of either), the true cut in the middle of the
  // cross-fade, its transition range the cross-fade. Else a hard seam: a cut without a
  // transition range (scored within +-0.5 s), unless the behaviour goes on across it: then the
  // two truth segments are one.
  void append(const Motion& part, int from, int to, std::vector<TruthSegment> truth, const std::string& path,
              double overlapSeconds = 0) {
    int start = sequence_.motion.frameCount, overlap = 0;
    if (parts_.empty()) {
      // The first part as it stands; a clip carries no file text, and the join is no file's.
      sequence_.motion = extractClip(part, from, to, /*inPlace=*/false);
    } else if (part.joints.size() != sequence_.motion.joints.size() || part.fps != sequence_.motion.fps) {
      throw InputError(path, 0, "skeleton or frame rate differs from the parts before it");
    } else if (overlapSeconds > 0) {
      const int previous = parts_.back().second - parts_.back().first;
      overlap = std::min({int(std::lround(overlapSeconds * part.fps)), previous / 3, (to - from) / 3});
      appendCrossFaded(sequence_.motion, part, from, to, overlap);
      start -= overlap;
    } else {
      appendAligned(sequence_.motion, part, from, to);
    }
    const int shift = start - from;
    if (!parts_.empty()) parts_.back().second = start;
    parts_.push_back({start, sequence_.motion.frameCount});
    std::vector<TruthSegment>& joined = sequence_.truth;
    if (overlap > 0 && !joined.empty()) {
      // The earlier behaviour ends in the middle of the cross-fade.
      joined.back().end = start + overlap / 2;
      joined.back().endCutLo = start;
      joined.back().endCutHi = start + overlap;
    }
    for (TruthSegment t : truth) {
      t.start += shift;
      t.end += shift;
      if (t.endCutLo >= 0 && t.endCutHi >= 0) {
        t.endCutLo += shift;
        t.endCutHi += shift;
      }
      if (overlap > 0 && !joined.empty() && t.start < joined.back().end) t.start = joined.back().end;
      if (overlap == 0 && !joined.empty() && joined.back().end == start && t.start == start) {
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

  // blend: the pose jump at each seam spread over both sides (blendSeam); else the parts stay
  // as they are.
  Sequence finish(bool blendSeams) && {
    // Each side blends over at most a third of its part, so a short cut keeps its own middle.
    const int blend = int(std::lround(kSeamBlendSeconds * sequence_.motion.fps));
    for (std::size_t i = 1; blendSeams && i < parts_.size(); ++i) {
      const auto [leftStart, leftEnd] = parts_[i - 1];
      const auto [rightStart, rightEnd] = parts_[i];
      blendSeam(sequence_.motion, rightStart, std::min(blend, (leftEnd - leftStart) / 3),
                std::min(blend, (rightEnd - rightStart) / 3));
    }
    return std::move(sequence_);
  }

 private:
  Sequence sequence_;
  std::vector<std::pair<int, int> > parts_;  // joined frames [start, end) of each part
};

}  // namespace

std::string requireString(const nlohmann::json& object, const char* key, const std::string& where) {
  if (!object.contains(key) || !object[key].is_string())
    throw InputError(where, 0, std::string("expected a string \"") + key + "\"");
  return object[key].get<std::string>();
}

namespace {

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

}  // namespace

void readCutsCsv(const std::string& csvPath, std::map<std::string, CutInfo>& cuts) {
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

namespace {

Sequence joinCuts(const nlohmann::json& join, std::uint32_t seed, const fs::path& data, const std::string& where) {
  const std::string asfPath = (data / requireString(join, "asf", where)).string();
  if (!join.contains("cuts") || !join["cuts"].is_array() || join["cuts"].size() < 2)
    throw InputError(where, 0, "expected \"cuts\": an array of at least two AMC file names");
  std::map<std::string, CutInfo> cuts;
  const nlohmann::json csvs = join.contains("cuts_csv") && join["cuts_csv"].is_array()
                                  ? join["cuts_csv"]
                                  : nlohmann::json::array({requireString(join, "cuts_csv", where)});
  for (const auto& csv : csvs) {
    if (!csv.is_string()) throw InputError(where, 0, "expected \"cuts_csv\": a file name or an array of them");
    readCutsCsv((data / csv.get<std::string>()).string(), cuts);
  }

  const std::string seams = join.value("seams", std::string("crossfade"));
  if (seams != "crossfade" && seams != "hard")
    throw InputError(where, 0, "expected \"seams\": \"crossfade\" or \"hard\", got \"" + seams + "\"");
  SeamRandom random(seed);

  const AsfHandle asf = parseAsf(readFile(asfPath), asfPath);
  Joiner joiner;
  std::string actor;
  for (const auto& entry : join["cuts"]) {
    if (!entry.is_string()) throw InputError(where, 0, "expected cut file names as strings");
    const fs::path path = data / entry.get<std::string>();
    const std::string name = path.filename().string();
    auto info = cuts.find(name);
    if (info == cuts.end()) throw InputError(where, 0, "no cuts_csv row for cut '" + name + "'");
    if (actor.empty()) actor = info->second.actor;
    if (info->second.actor != actor)
      throw InputError(where, 0,
                       "cut '" + name + "' is by actor " + info->second.actor + ", the others by " + actor +
                           ": one actor per sequence");
    const Motion cut = parseAmc(asf, readFile(path.string()), path.string());
    if (cut.frameCount < info->second.end)
      throw InputError(
          path.string(), 0,
          "has " + std::to_string(cut.frameCount) + " frames, the cuts CSV says " + std::to_string(info->second.end));
    const int from = info->second.start - 1, to = info->second.end;
    const double overlap = seams == "crossfade"
                               ? kCrossFadeSeconds[0] + (kCrossFadeSeconds[1] - kCrossFadeSeconds[0]) * random.next()
                               : 0.0;
    joiner.append(cut, from, to, {{from, to, info->second.label, -1, -1}}, path.string(), overlap);
  }
  return std::move(joiner).finish(/*blendSeams=*/false);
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
  return std::move(joiner).finish(/*blendSeams=*/true);
}

}  // namespace

Sequence loadSequence(const nlohmann::json& entry, const fs::path& data, const std::string& where, double& parseMs) {
  const auto started = Clock::now();
  Sequence sequence;
  if (entry.contains("join")) {
    sequence = joinCuts(entry["join"], entry.value("seed", std::uint32_t(0)), data, where);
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
  if (entry.contains("tempo")) {
    const nlohmann::json& tempo = entry["tempo"];
    if (!tempo.is_number() || !(tempo.get<double>() >= 0.25 && tempo.get<double>() <= 4))
      throw InputError(where, 0, "expected \"tempo\" to be a number from 0.25 to 4");
    sequence.motion.fps *= tempo.get<double>();
  }
  parseMs = msSince(started);
  return sequence;
}

namespace {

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
          {"splices", result.splices},
          {"time_scale_s", result.timeScale},
          {"calm_change", result.calmChange},
          {"params", paramsToJson(result.params)},
          {"timings_ms", timingsJson(result, parseMs)}};
}

// Runs the entry in a child process of its own (children.h): its JSON, its peak memory and CPU time.
nlohmann::json runInChild(const nlohmann::json& entry, const nlohmann::json& baseParams, const fs::path& data,
                          const std::string& where, const std::string& exportDir) {
  nlohmann::json out;
  runInChildren(
      1, 1,
      [&](std::size_t) {
        try {
          return runSequence(entry, baseParams, data, where, exportDir).dump();
        } catch (const InputError& error) {
          return nlohmann::json{{"error", error.what()}}.dump();
        } catch (const std::bad_alloc&) {
          return nlohmann::json{{"error", "out of memory"}}.dump();
        } catch (const std::exception& error) {
          return nlohmann::json{{"error", std::string("internal error: ") + error.what()}}.dump();
        }
      },
      [&](std::size_t, const ChildOutcome& child) {
        out = child.died
                  ? nlohmann::json{{"error", "the child process died (signal " + std::to_string(child.signal) + ")"}}
                  : nlohmann::json::parse(child.text);
        out["peak_rss_mb"] = child.peakRssMb;
        // CPU time of the child: unlike the wall-clock stage times, not inflated by a busy machine.
        out["cpu_s"] = child.cpuSeconds;
      });
  return out;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Seconds with two decimals; a dash for null (no reported cut to measure).
std::string seconds(const nlohmann::ordered_json& value) { return value.is_null() ? "–" : fixed(value, 2); }

std::string signedChange(double value, double from) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3f", value - from);
  return text;
}

// The scores averaged over a group of sequences (their rows in results.json).
constexpr const char* kMetrics[] = {"accuracy", "precision", "recall", "tolerant_accuracy"};
constexpr const char* kStages[] = {"initial", "aca", "final"};

nlohmann::json meanScores(const std::vector<const nlohmann::json*>& rows,
                          const std::function<const nlohmann::json&(const nlohmann::json&)>& pick) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* metric : kMetrics) {
    double sum = 0;
    for (const nlohmann::json* row : rows) sum += pick(*row)[metric].get<double>();
    out[metric] = rows.empty() ? 0.0 : sum / double(rows.size());
  }
  // The cut error of the group: the median over all its true cuts (pooled), in seconds.
  std::vector<double> errors;
  for (const nlohmann::json* row : rows)
    for (const auto& offset : pick(*row)["true_cut_offsets"])
      errors.push_back(std::abs(offset.get<int>()) / (*row)["fps"].get<double>());
  const double error = median(errors);
  out["cut_error_s"] = error >= 0 ? nlohmann::json(error) : nlohmann::json();
  int exact = 0;
  for (const nlohmann::json* row : rows) exact += pick(*row)["k"] == pick(*row)["k_true"];
  out["k_exact"] = exact;
  return out;
}

nlohmann::json groupSummary(const std::vector<const nlohmann::json*>& rows) {
  nlohmann::json out = {{"sequences", rows.size()}};
  for (const char* stage : kStages)
    out[stage] = meanScores(rows, [stage](const nlohmann::json& row) -> const nlohmann::json& { return row[stage]; });
  const nlohmann::json* worst = nullptr;
  for (const nlohmann::json* row : rows)
    if (!worst || (*row)["final"]["accuracy"].get<double>() < (*worst)["final"]["accuracy"].get<double>()) worst = row;
  if (worst) out["worst"] = {{"name", (*worst)["name"]}, {"accuracy", (*worst)["final"]["accuracy"]}};
  double total = 0;
  for (const nlohmann::json* row : rows) total += (*row)["timings_ms"]["total"].get<double>();
  out["total_ms"] = rows.empty() ? 0.0 : total / double(rows.size());
  const bool variants = !rows.empty() && std::all_of(rows.begin(), rows.end(),
                                                     [](const nlohmann::json* row) { return row->contains("paper"); });
  if (variants) {
    out["paper"] = meanScores(rows, [](const nlohmann::json& row) -> const nlohmann::json& { return row["paper"]; });
    for (const std::string& addition : additionNames())
      out["without"][addition] = meanScores(
          rows, [&addition](const nlohmann::json& row) -> const nlohmann::json& { return row["without"][addition]; });
  }
  return out;
}

std::string scoreCells(const nlohmann::ordered_json& s) {
  return fixed(s["accuracy"], 3) + " | " + fixed(s["precision"], 3) + " | " + fixed(s["recall"], 3);
}

std::string markdown(const nlohmann::ordered_json& report) {
  std::string md = "# motionseg bench\n\n";
  md += "Generated by `motionseg bench` on " + report["date"].get<std::string>() + " from `" +
        report["manifest"].get<std::string>() + "`. Do not edit: run the bench again.\n\n";
  md +=
      "Accuracy, precision and recall as in metrics.h (Hungarian-matched frame accuracy; cuts within "
      "the truth's transition range, else within 0.5 s); tolerant accuracy: frames outside the transition "
      "ranges, each cluster taken as its majority label (as third parties compare TMM, ACA and HACA). "
      "Cut error: the median over the true cuts of the distance to the nearest reported cut, in seconds "
      "(a group's: over all its true cuts). k right: sequences whose k found is the true k. Means are over "
      "the sequences of each group; `development` is the groups " +
      report["development"].dump() + " together.\n\n";
  const nlohmann::ordered_json& groups = report["groups"];
  const bool variants = !report["quick"].get<bool>();
  md += std::string(
            "| group | sequences | accuracy | precision | recall | tolerant acc. | cut error s | k right | "
            "worst (accuracy) | mean ms |") +
        (variants ? " paper accuracy |\n|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n"
                  : "\n|---|---:|---:|---:|---:|---:|---:|---:|---|---:|\n");
  for (const auto& [name, g] : groups.items()) {
    const auto& f = g["final"];
    md += "| " + name + " | " + std::to_string(g["sequences"].get<int>()) + " | " + scoreCells(f) + " | " +
          fixed(f["tolerant_accuracy"], 3) + " | " + seconds(f["cut_error_s"]) + " | " +
          std::to_string(f["k_exact"].get<int>()) + " | " + g["worst"]["name"].get<std::string>() + " (" +
          fixed(g["worst"]["accuracy"], 3) + ") | " + fixed(g["total_ms"], 0) + " |" +
          (variants ? " " + fixed(g["paper"]["accuracy"], 3) + " |" : "") + "\n";
  }

  md +=
      "\nStage by stage: accuracy / precision / recall of the CFSFDP segmentation, of ACA's before the "
      "cut refinement, and final.\n\n| group | CFSFDP | ACA | final |\n|---|---|---|---|\n";
  auto triple = [](const nlohmann::ordered_json& s) {
    return fixed(s["accuracy"], 3) + " / " + fixed(s["precision"], 3) + " / " + fixed(s["recall"], 3);
  };
  for (const auto& [name, g] : groups.items())
    md += "| " + name + " | " + triple(g["initial"]) + " | " + triple(g["aca"]) + " | " + triple(g["final"]) + " |\n";

  if (variants) {
    md +=
        "\nWhat each of motionseg's additions brings: mean final accuracy with that one left out (`--without "
        "NAME`, pipeline.h Additions), and its change; the last row leaves out all of them (the paper as "
        "published, `--method paper`).\n\n| left out |";
    std::string rule = "|---|";
    for (const auto& [name, g] : groups.items()) {
      md += " " + name + " |";
      rule += "---:|";
    }
    md += "\n" + rule + "\n";
    auto line = [&](const std::string& what,
                    const std::function<const nlohmann::ordered_json&(const nlohmann::ordered_json&)>& pick) {
      md += "| " + what + " |";
      for (const auto& [name, g] : groups.items()) {
        const double value = pick(g)["accuracy"].get<double>();
        md += " " + fixed(value, 3) +
              (pick(g) == g["final"] ? "" : " (" + signedChange(value, g["final"]["accuracy"]) + ")") + " |";
      }
      md += "\n";
    };
    line("nothing (motionseg)",
         [](const nlohmann::ordered_json& g) -> const nlohmann::ordered_json& { return g["final"]; });
    for (const std::string& addition : additionNames())
      line("`" + addition + "`", [&addition](const nlohmann::ordered_json& g) -> const nlohmann::ordered_json& {
        return g["without"][addition];
      });
    line("all (the paper as published)",
         [](const nlohmann::ordered_json& g) -> const nlohmann::ordered_json& { return g["paper"]; });
  }

  md +=
      "\nEvery sequence. Times are wall-clock per stage (parse includes joining or synthesising); CPU s is the "
      "child process's user + system time; peak memory: " +
      report["peak_memory"].get<std::string>() + ".\n\n";
  md += std::string(
            "| sequence | group | frames | reduced | k found / true | accuracy | precision | recall | tolerant | "
            "cut error s | initial acc. |") +
        (variants ? " paper k | paper acc. |" : "") +
        " parse ms | features ms | cfsfdp ms | aca ms | total ms | CPU s | peak MB |\n|---|---|";
  for (int column = 0; column < (variants ? 17 : 15); ++column) md += "---:|";
  md += "\n";
  for (const auto& row : report["sequences"]) {
    const std::string name = row["name"].get<std::string>(), group = row["group"].get<std::string>();
    if (row.contains("error")) {
      md += "| " + name + " | " + group + " | error: " + row["error"].get<std::string>() + " |\n";
      continue;
    }
    const auto& f = row["final"];
    const auto& t = row["timings_ms"];
    md += "| " + name + " | " + group + " | " + std::to_string(row["frames"].get<int>()) + " | " +
          std::to_string(row["reduced_frames"].get<int>()) + " | " + std::to_string(f["k"].get<int>()) + " / " +
          std::to_string(f["k_true"].get<int>()) + " | " + scoreCells(f) + " | " + fixed(f["tolerant_accuracy"], 3) +
          " | " + seconds(f["median_cut_error_s"]) + " | " + fixed(row["initial"]["accuracy"], 3) + " |";
    if (variants)
      md += " " + std::to_string(row["paper"]["k"].get<int>()) + " | " + fixed(row["paper"]["accuracy"], 3) + " |";
    md += " " + fixed(t["parse"], 0) + " | " + fixed(t["features"], 0) + " | " + fixed(t["cfsfdp"], 0) + " | " +
          fixed(t["aca"], 0) + " | " + fixed(t["total"], 0) + " | " + fixed(row["cpu_s"], 2) + " | " +
          fixed(row["peak_rss_mb"], 0) + " |\n";
  }
  if (report.contains("library") && !report["library"].empty()) md += "\n" + libraryMarkdown(report["library"]);
  return md;
}

struct Manifest {
  nlohmann::json json;
  std::string path;
  fs::path data, out;
  nlohmann::json params, development;
};

Manifest readManifest(const Args& args) {
  Manifest m;
  m.path = args.get("manifest", "bench/manifest.json");
  m.json = readManifestJson(m.path);
  const fs::path manifestDir = fs::absolute(fs::path(m.path)).parent_path();
  m.data = manifestDataFolder(args, m.path, m.json);
  m.out = args.has("out") ? fs::path(args.get("out")) : manifestDir / "results";
  m.params = m.json.value("params", nlohmann::json::object());
  paramsFromJson(m.params);  // fail now, not in every child
  m.development = m.json.value("development", nlohmann::json::array());
  return m;
}

// One manifest entry, in a child process of its own, then its variants, each in a child of its
// own so that the times and the memory are motionseg's alone: the paper as published and
// motionseg with one addition left out (their final scores). Progress on stderr.
nlohmann::json benchEntry(const Manifest& m, const nlohmann::json& entry, const std::string& where,
                          const std::string& name, const std::string& group, bool quick, const std::string& exportDir) {
  std::fprintf(stderr, "bench: %s ...", name.c_str());
  std::fflush(stderr);
  const auto started = Clock::now();
  nlohmann::json row = runInChild(entry, m.params, m.data, where, exportDir);
  auto variant = [&](const char* key, const std::string& value) -> nlohmann::json {
    nlohmann::json params = m.params;
    params[key] = value;
    const nlohmann::json run = runInChild(entry, params, m.data, where, "");
    if (!row.contains("error") && run.contains("error"))
      row["error"] = std::string(key) + " " + value + ": " + run["error"].get<std::string>();
    return run.contains("final") ? run["final"] : nlohmann::json();
  };
  if (!row.contains("error") && !quick) {
    row["paper"] = variant("method", "paper");
    row["without"] = nlohmann::json::object();
    for (const std::string& addition : additionNames()) row["without"][addition] = variant("without", addition);
  }
  row["name"] = name;
  row["group"] = group;
  if (entry.contains("seed")) row["seed"] = entry["seed"];
  if (row.contains("error")) {
    std::fprintf(stderr, " %s\n", row["error"].get<std::string>().c_str());
  } else {
    const auto& f = row["final"];
    std::fprintf(stderr, " accuracy %.3f, precision %.3f, recall %.3f, k %d/%d, %.2f s, %.0f MB\n",
                 f["accuracy"].get<double>(), f["precision"].get<double>(), f["recall"].get<double>(),
                 f["k"].get<int>(), f["k_true"].get<int>(), msSince(started) / 1000.0,
                 row["peak_rss_mb"].get<double>());
  }
  return row;
}

// The groups in the order they first appear, the development benchmark after the last group it
// holds; a sequence that failed is in no mean.
nlohmann::ordered_json summariseGroups(const nlohmann::json& rows, const nlohmann::json& development) {
  const auto inDevelopment = [&](const std::string& group) {
    return std::find(development.begin(), development.end(), group) != development.end();
  };
  std::vector<std::string> order;
  std::map<std::string, std::vector<const nlohmann::json*> > members;
  std::vector<const nlohmann::json*> developmentRows;
  for (const auto& row : rows) {
    if (row.contains("error")) continue;
    const std::string group = row["group"].get<std::string>();
    if (!members.count(group)) order.push_back(group);
    members[group].push_back(&row);
    if (inDevelopment(group)) developmentRows.push_back(&row);
  }
  nlohmann::ordered_json groups = nlohmann::ordered_json::object();
  bool developmentPlaced = developmentRows.empty();
  for (std::size_t i = 0; i < order.size(); ++i) {
    groups[order[i]] = groupSummary(members[order[i]]);
    const bool lastOfDevelopment =
        inDevelopment(order[i]) && std::none_of(order.begin() + std::ptrdiff_t(i) + 1, order.end(), inDevelopment);
    if (!developmentPlaced && lastOfDevelopment) {
      groups["development"] = groupSummary(developmentRows);
      developmentPlaced = true;
    }
  }
  return groups;
}

void writeReport(const Manifest& m, const nlohmann::ordered_json& report) {
  std::error_code error;
  fs::create_directories(m.out, error);
  if (error) throw InputError(m.out.string(), 0, "cannot create the output folder: " + error.message());
  const std::string jsonPath = (m.out / "results.json").string(), mdPath = (m.out / "results.md").string();
  std::ofstream(jsonPath) << report.dump(2) << "\n";
  std::ofstream(mdPath) << markdown(report);
  if (!fs::exists(jsonPath) || !fs::exists(mdPath)) throw InputError(m.out.string(), 0, "cannot write the results");
  nlohmann::json brief = nlohmann::json::object();
  for (const auto& [name, g] : report["groups"].items())
    brief[name] = {
        {"accuracy", g["final"]["accuracy"]}, {"precision", g["final"]["precision"]}, {"recall", g["final"]["recall"]}};
  std::printf("%s\n", nlohmann::json({{"results", jsonPath}, {"table", mdPath}, {"groups", brief}}).dump().c_str());
}

}  // namespace

int commandBench(const Args& args) {
  if (args.has("help")) {
    std::puts(
        "usage: motionseg bench [--manifest bench/manifest.json] [--data DIR] [--out DIR] [--only NAME]\n"
        "                       [--group NAME] [--quick] [--export DIR]");
    return 0;
  }
  const Manifest m = readManifest(args);
  const std::string only = args.get("only"), onlyGroup = args.get("group");
  const bool quick = args.has("quick");
  const std::string exportDir = args.get("export");
  if (!exportDir.empty()) {
    std::error_code error;
    fs::create_directories(exportDir, error);
    if (error) throw InputError(exportDir, 0, "cannot create the export folder: " + error.message());
  }
  nlohmann::json rows = nlohmann::json::array();
  const bool librariesOnly = onlyGroup == "library";
  for (std::size_t index = 0; index < m.json["sequences"].size() && !librariesOnly; ++index) {
    const nlohmann::json& entry = m.json["sequences"][index];
    const std::string where = m.path + " sequence " + std::to_string(index + 1);
    const std::string name = requireString(entry, "name", where);
    const std::string group = entry.value("group", std::string("other"));
    if ((!only.empty() && name != only) || (!onlyGroup.empty() && group != onlyGroup)) continue;
    rows.push_back(benchEntry(m, entry, where, name, group, quick, exportDir));
  }
  // The behaviour library's scenarios: with the whole bench, --group library, or --only one of them.
  const nlohmann::json libraries =
      onlyGroup.empty() || librariesOnly ? benchLibrary(m.json, m.data, m.path, only) : nlohmann::json::array();
  if (rows.empty() && libraries.empty())
    throw InputError("arguments", 0, "no sequence named '" + only + onlyGroup + "' in " + m.path);
  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  writeReport(m,
              {{"generated_by", "motionseg bench"},
               {"date", date},
               {"manifest", m.path},
               {"data", m.data.string()},
               {"quick", quick},
               {"development", m.development},
               {"peak_memory", "ru_maxrss of a child process that runs only that sequence (load, pipeline, scoring)"},
               {"groups", summariseGroups(rows, m.development)},
               {"sequences", rows},
               {"library", libraries}});
  return 0;
}

#endif  // __EMSCRIPTEN__

}  // namespace motionseg::cli
