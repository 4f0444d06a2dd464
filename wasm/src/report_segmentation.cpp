// The segmentation documents of report.h: parameters in and out, `segment` and `eval` output.
// The native CLI and the Node CLI (through WASM) both print these, so they exist only here.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "motionseg/error.h"
#include "motionseg/report.h"

namespace motionseg {
namespace {

// Parameter names are the CLI flag names. Ranges are what the pipeline can run in bounded
// time and memory (e.g. nmax sizes an n x nmax buffer), not what is sensible; docs/cli.md says
// what is sensible.
struct IntParam {
  const char* key;
  int SegmentationParams::*field;
  int lo, hi;
};
struct RealParam {
  const char* key;
  double SegmentationParams::*field;
  double lo, hi;
  bool loExclusive;
};

constexpr IntParam kIntParams[] = {
    {"k", &SegmentationParams::knn, 1, 100},
    {"nmax", &SegmentationParams::nmax, 1, 1000},
    {"clusters", &SegmentationParams::clusters, 0, 100},
    {"downsample", &SegmentationParams::downsample, 0, 1000},
    {"max-run", &SegmentationParams::maxRun, 1, 1000},
    {"iterations", &SegmentationParams::maxIterations, 0, 1000},
};
// merge and velocity-weight: a negative value means "automatic".
constexpr RealParam kRealParams[] = {
    {"merge", &SegmentationParams::mergeThreshold, -1e300, 1e300, false},
    {"bandwidth", &SegmentationParams::bandwidthScale, 0, 1e6, true},
    {"velocity-weight", &SegmentationParams::velocityWeight, -1e300, 1e6, false},
};

[[noreturn]] void fail(const std::string& message) { throw InputError("parameters", 0, message); }

// The parameters that are words (pipeline.h Additions): "method" is "motionseg" (all additions)
// or "paper" (none); "without" lists additions to leave out, comma-separated.
constexpr const char* kMethodKey = "method";
constexpr const char* kWithoutKey = "without";
struct AdditionName {
  const char* name;
  bool Additions::*member;
};
constexpr AdditionName kAdditionNames[] = {
    {"context", &Additions::context},       {"k-checks", &Additions::countChecks},
    {"merges", &Additions::mergeTurns},     {"windows", &Additions::windows},
    {"min-behaviour", &Additions::minBehaviour}, {"refinement", &Additions::refinement},
    {"splices", &Additions::splices},
};


Additions methodOf(const nlohmann::json& value) {
  if (value == "motionseg") return Additions{};
  if (value == "paper") return Additions::none();
  fail(std::string(kMethodKey) + " expects 'motionseg' or 'paper', got " + value.dump());
}

// Leaves out each addition named in `value` ("refinement,windows").
void leaveOut(const nlohmann::json& value, Additions& additions) {
  if (!value.is_string()) fail(std::string(kWithoutKey) + " expects a list of additions, got " + value.dump());
  const std::string text = value.get<std::string>();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    if (!name.empty()) {
      const AdditionName* found = nullptr;
      for (const AdditionName& a : kAdditionNames)
        if (name == a.name) found = &a;
      if (!found) {
        std::string known;
        for (const std::string& n : additionNames()) known += (known.empty() ? "" : ", ") + n;
        fail("unknown addition '" + name + "' in " + kWithoutKey + " (known: " + known + ")");
      }
      additions.*found->member = false;
    }
    start = comma + 1;
  }
}

double numberOf(const std::string& key, const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    char* end = nullptr;
    errno = 0;
    double parsed = std::strtod(text.c_str(), &end);
    const bool blank = text.find_first_not_of(" \t") == std::string::npos;
    if (!blank && *end == '\0' && errno != ERANGE && std::isfinite(parsed)) return parsed;
    fail(key + " expects a number, got '" + text + "'");
  }
  fail(key + " expects a number, got " + value.dump());
}

std::string show(double value) {
  nlohmann::json j = value;
  return j.dump();
}

nlohmann::json segmentsJson(const std::vector<Segment>& segments) {
  nlohmann::json out = nlohmann::json::array();
  for (const Segment& s : segments) out.push_back({{"start", s.start}, {"end", s.end}, {"cluster", s.cluster}});
  return out;
}

}  // namespace

SegmentationParams paramsFromJson(const nlohmann::json& json) {
  SegmentationParams params;
  if (json.is_null()) return params;
  if (!json.is_object()) fail("expected an object of parameters, got " + json.dump());
  for (auto it = json.begin(); it != json.end(); ++it) {
    const std::string& key = it.key();
    // json objects iterate in key order: "method" is read before "without" narrows it.
    bool known = key == kMethodKey || key == kWithoutKey;
    if (key == kMethodKey) params.additions = methodOf(it.value());
    if (key == kWithoutKey) leaveOut(it.value(), params.additions);
    for (const IntParam& p : kIntParams) {
      if (key != p.key) continue;
      known = true;
      const double value = numberOf(key, it.value());
      if (value != std::floor(value)) fail(key + " expects an integer, got " + show(value));
      if (value < p.lo || value > p.hi)
        fail(key + " must be in " + std::to_string(p.lo) + ".." + std::to_string(p.hi) + ", got " + show(value));
      params.*p.field = int(value);
    }
    for (const RealParam& p : kRealParams) {
      if (key != p.key) continue;
      known = true;
      const double value = numberOf(key, it.value());
      if ((p.loExclusive ? value <= p.lo : value < p.lo) || value > p.hi)
        fail(key + " must be " + (p.loExclusive ? "greater than " : "at least ") + show(p.lo) +
             " and at most " + show(p.hi) + ", got " + show(value));
      params.*p.field = value;
    }
    if (!known) {
      std::string names;
      for (const IntParam& p : kIntParams) names += std::string(names.empty() ? "" : ", ") + p.key;
      for (const RealParam& p : kRealParams) names += std::string(", ") + p.key;
      names += std::string(", ") + kMethodKey + ", " + kWithoutKey;
      fail("unknown parameter '" + key + "' (known: " + names + ")");
    }
  }
  return params;
}

std::vector<std::string> additionNames() {
  std::vector<std::string> names;
  for (const AdditionName& a : kAdditionNames) names.push_back(a.name);
  return names;
}

nlohmann::json paramsToJson(const SegmentationParams& params) {
  nlohmann::json out = nlohmann::json::object();
  const bool paper = params.additions == Additions::none();
  out[kMethodKey] = paper ? "paper" : "motionseg";
  std::string without;
  for (const AdditionName& a : kAdditionNames)
    if (!paper && !(params.additions.*a.member)) without += std::string(without.empty() ? "" : ",") + a.name;
  out[kWithoutKey] = without;
  for (const IntParam& p : kIntParams) out[p.key] = params.*p.field;
  for (const RealParam& p : kRealParams) out[p.key] = params.*p.field;
  return out;
}

nlohmann::json segmentationJson(const SegmentationResult& result, double parseMs) {
  nlohmann::json decisions = nlohmann::json::array();
  for (const auto& d : result.cutDecisions)
    decisions.push_back({{"cut", d.cut}, {"aca", d.aca}, {"frames", d.frames}, {"to_before", d.toBefore},
                         {"to_after", d.toAfter}});
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& segments : result.acaTrace) trace.push_back(segmentsJson(segments));
  return {{"frames", result.frames},
          {"fps", result.fps},
          {"k", result.k},
          {"segments", segmentsJson(result.segments)},
          {"splices", result.splices},
          {"initial", {{"k", result.initialK}, {"windows", result.initialWindows}, {"segments", segmentsJson(result.initialSegments)}}},
          {"aca", {{"segments", segmentsJson(result.acaSegments)}, {"trace", trace}}},
          {"cut_decisions", decisions},
          {"params", paramsToJson(result.params)},
          {"reduced_frames", result.reducedStart.size()},
          {"energy", result.energy},
          {"timings_ms", timingsJson(result, parseMs)}};
}

nlohmann::json timingsJson(const SegmentationResult& result, double parseMs) {
  // total: loading the file plus the whole pipeline.
  return {{"parse", parseMs},
          {"features", result.timings.features},
          {"cfsfdp", result.timings.cfsfdp},
          {"aca", result.timings.aca},
          {"total", parseMs + result.timings.total}};
}

nlohmann::json scoresJson(const Scores& s) {
  nlohmann::json reported = nlohmann::json::array(), windows = nlohmann::json::array();
  for (std::size_t i = 0; i < s.cutFrames.size(); ++i)
    reported.push_back({{"frame", s.cutFrames[i]}, {"match", i < s.cutMatch.size() ? s.cutMatch[i] : -1}});
  for (const CutWindow& w : s.trueCutWindows) windows.push_back({{"frame", w.frame}, {"lo", w.lo}, {"hi", w.hi}});
  return {{"accuracy", s.accuracy},
          {"tolerant_accuracy", s.tolerantAccuracy},
          {"precision", s.precision},
          {"recall", s.recall},
          {"k", s.k},
          {"k_true", s.kTrue},
          {"cuts", s.cuts},
          {"true_cuts", s.trueCuts},
          {"correct_cuts", s.correctCuts},
          {"cluster_to_label", s.clusterToLabel},
          {"labels", s.labels},
          {"reported_cuts", reported},
          {"true_cut_windows", windows},
          {"true_cut_offsets", s.trueCutOffsets},
          {"median_cut_error_s", s.medianCutError >= 0 ? nlohmann::json(s.medianCutError) : nlohmann::json()}};
}

nlohmann::json evaluationJson(const Scores& final, const Scores& initial) {
  nlohmann::json out = scoresJson(final);
  out["initial"] = scoresJson(initial);
  return out;
}

}  // namespace motionseg
