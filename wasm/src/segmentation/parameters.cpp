// The parameter and addition tables (parameters.h), and the JSON read and written with them.
#include "motionseg/segmentation/parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/text_scan.h"
#include "motionseg/error.h"

namespace motionseg {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr double kHuge = 1e300;

// The two parameters that are words (the additions, pipeline.h).
constexpr const char* kMethodKey = "method";
constexpr const char* kWithoutKey = "without";

[[noreturn]] void fail(const std::string& message) { throw InputError("parameters", 0, message); }

std::string show(double value) { return nlohmann::json(value).dump(); }

double numberOf(const std::string& key, const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    double parsed = 0;
    if (detail::parseDouble(text, parsed)) return parsed;
    fail(key + " expects a number, got " + detail::quoteToken(text));
  }
  fail(key + " expects a number, got " + detail::quoteToken(value.dump()));
}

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
      const auto& table = additionInfo();
      const auto found =
          std::find_if(table.begin(), table.end(), [&](const AdditionInfo& a) { return name == a.name; });
      if (found == table.end()) {
        std::string known;
        for (const std::string& n : additionNames()) known += (known.empty() ? "" : ", ") + n;
        fail("unknown addition " + detail::quoteToken(name) + " in " + kWithoutKey + " (known: " + known + ")");
      }
      additions.*found->member = false;
    }
    start = comma + 1;
  }
}

// Checks value against p's range (and integrality) and stores it.
void setParameter(const ParameterInfo& p, double value, SegmentationParams& params) {
  const std::string key = p.name;
  if (p.integer && value != std::floor(value)) fail(key + " expects an integer, got " + show(value));
  if ((p.loExclusive ? value <= p.lo : value < p.lo) || value > p.hi) {
    if (p.integer)
      fail(key + " must be in " + std::to_string(int(p.lo)) + ".." + std::to_string(int(p.hi)) + ", got " +
           show(value));
    fail(key + " must be " + (p.loExclusive ? "greater than " : "at least ") + show(p.lo) + " and at most " +
         show(p.hi) + ", got " + show(value));
  }
  if (p.intField)
    params.*p.intField = int(value);
  else
    params.*p.realField = value;
}

double valueOf(const ParameterInfo& p, const SegmentationParams& params) {
  return p.intField ? double(params.*p.intField) : params.*p.realField;
}

}  // namespace

const std::vector<ParameterInfo>& parameterInfo() {
  using P = SegmentationParams;
  static const std::vector<ParameterInfo> table = {
      {"k", "K neighbours", "Neighbours for the CFSFDP density (paper: 5).",
       "CFSFDP density uses the K nearest frames; a larger K smooths the decision graph.", 1, 100, false, true, 1, true,
       5, &P::knn, nullptr},
      {"nmax", "n_max", "Longest ACA segment, in reduced frames (paper: 60).",
       "Behaviours longer than this are cut into several segments of the same cluster.", 1, 1000, false, true, 1, true,
       60, &P::nmax, nullptr},
      {"downsample", "Downsample", "Keep every n-th frame; 0 = chosen from the fps.",
       "Timing reduction, step 1: keep every n-th frame before merging near-identical ones (automatic: about 30 a "
       "second).",
       0, 1000, false, true, 1, true, kNone, &P::downsample, nullptr},
      {"merge", "Merge threshold", "Merge near-identical frames: −1 auto, 0 off.",
       "Timing reduction, step 2: consecutive frames closer than this (feature units) become one reduced frame.",
       -kHuge, kHuge, false, false, 0.01, true, kNone, nullptr, &P::mergeThreshold},
      {"max-run", "Max run", "Most blocks one reduced frame may stand for.",
       "Timing reduction, step 2: a run of near-identical blocks is merged into one reduced frame of at most this "
       "many blocks.",
       1, 1000, false, true, 1, false, kNone, &P::maxRun, nullptr},
      {"bandwidth", "Kernel bandwidth", "Scales the kernel width; smaller = sharper.",
       "Multiplies the data-driven Gaussian kernel sigma (Eq. 9); smaller values separate behaviours more sharply.", 0,
       1e6, true, false, 0.05, true, kNone, nullptr, &P::bandwidthScale},
      {"iterations", "ACA iterations", "ACA iterations at most.",
       "Coordinate descent stops earlier when the energy stops falling.", 0, 1000, false, true, 1, false, kNone,
       &P::maxIterations, nullptr},
      {"velocity-weight", "Velocity weight", "Weight of the velocities against the distances; < 0 balanced.",
       "Scales the frame feature's velocity groups against its centre distances (balanced: each group at unit spread).",
       -kHuge, 1e6, false, false, 0.1, false, kNone, nullptr, &P::velocityWeight},
      {"clusters", "Clusters", "0 = found by CFSFDP; a number forces k.",
       "0 lets CFSFDP choose k where the sorted weights fall furthest; a number forces k clusters: nothing merges "
       "them, none is absorbed away, and ACA stops before an iteration that would empty one.",
       0, 100, false, true, 1, true, kNone, &P::clusters, nullptr},
  };
  return table;
}

const std::vector<AdditionInfo>& additionInfo() {
  static const std::vector<AdditionInfo> table = {
      {"context", "CFSFDP on the behaviour context (±1 s, ±0.45 s for short actions)", &Additions::context},
      {"k-checks", "Checks on k (largest weight gap, splits)", &Additions::countChecks},
      {"merges", "Mirror-image clusters that take turns, or that follow in a fixed order, merged",
       &Additions::mergeTurns},
      {"windows", "Takes over 80 s in linked windows", &Additions::windows},
      {"min-behaviour", "Behaviours under 1.5 s absorbed (not for short actions)", &Additions::minBehaviour},
      {"refinement", "Cuts refined after ACA", &Additions::refinement},
      {"splices", "Splices (where the recording jumps) are cuts", &Additions::splices},
      {"time-scale", "Short actions: windows 0.45 times as long, cuts at the largest change", &Additions::timeScale},
      {"decode", "Short actions: decoded frame by frame against their own clusters", &Additions::decode},
      {"rest", "Short actions: a cut away from the poses the take returns to joins two phases", &Additions::rest},
  };
  return table;
}

std::vector<std::string> additionNames() {
  std::vector<std::string> names;
  for (const AdditionInfo& a : additionInfo()) names.push_back(a.name);
  return names;
}

SegmentationParams paramsFromJson(const nlohmann::json& json) {
  SegmentationParams params;
  if (json.is_null()) return params;
  if (!json.is_object()) fail("expected an object of parameters, got " + json.dump());
  const auto& table = parameterInfo();
  for (auto it = json.begin(); it != json.end(); ++it) {
    const std::string& key = it.key();
    // json objects iterate in key order: "method" is read before "without" narrows it.
    if (key == kMethodKey) {
      params.additions = methodOf(it.value());
      continue;
    }
    if (key == kWithoutKey) {
      leaveOut(it.value(), params.additions);
      continue;
    }
    const auto p = std::find_if(table.begin(), table.end(), [&](const ParameterInfo& q) { return key == q.name; });
    if (p == table.end()) {
      std::string names;
      for (const ParameterInfo& q : table) names += std::string(names.empty() ? "" : ", ") + q.name;
      fail("unknown parameter " + detail::quoteToken(key) + " (known: " + names + ", " + kMethodKey + ", " +
           kWithoutKey + ")");
    }
    setParameter(*p, numberOf(key, it.value()), params);
  }
  return params;
}

nlohmann::json paramsToJson(const SegmentationParams& params) {
  nlohmann::json out = nlohmann::json::object();
  const bool paper = params.additions == Additions::none();
  out[kMethodKey] = paper ? "paper" : "motionseg";
  std::string without;
  for (const AdditionInfo& a : additionInfo())
    if (!paper && !(params.additions.*a.member)) without += std::string(without.empty() ? "" : ",") + a.name;
  out[kWithoutKey] = without;
  for (const ParameterInfo& p : parameterInfo()) {
    if (p.intField)
      out[p.name] = params.*p.intField;
    else
      out[p.name] = params.*p.realField;
  }
  return out;
}

nlohmann::json describeParameters() {
  const SegmentationParams defaults;
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterInfo& p : parameterInfo()) {
    // JSON has no infinity: the open ends of a range are null.
    const auto bound = [](double v) { return std::abs(v) >= kHuge ? nlohmann::json() : nlohmann::json(v); };
    parameters.push_back({{"name", p.name},
                          {"label", p.label},
                          {"help", p.help},
                          {"detail", p.detail},
                          {"min", bound(p.lo)},
                          {"max", bound(p.hi)},
                          {"min_exclusive", p.loExclusive},
                          {"integer", p.integer},
                          {"step", p.step},
                          {"studio", p.studio},
                          {"default", valueOf(p, defaults)},
                          {"paper", std::isnan(p.paper) ? nlohmann::json() : nlohmann::json(p.paper)}});
  }
  nlohmann::json additions = nlohmann::json::array();
  for (const AdditionInfo& a : additionInfo()) additions.push_back({{"name", a.name}, {"label", a.label}});
  const nlohmann::json methods = nlohmann::json::array(
      {{{"name", "motionseg"},
        {"label", "motionseg"},
        {"help", "The paper with motionseg’s additions (docs/pipeline.md)."}},
       {{"name", "paper"},
        {"label", "paper"},
        {"help", "The paper alone, as published: CFSFDP on frame features, linear Eq. 7, ACA."}}});
  return {{"parameters", parameters}, {"additions", additions}, {"methods", methods}};
}

std::string parameterUsage(const std::string& indent, std::size_t width) {
  const SegmentationParams defaults;
  std::string out, line = indent;
  auto add = [&](const std::string& word) {
    if (line.size() + 1 + word.size() > width && line.size() > indent.size()) {
      out += line + "\n";
      line = indent;
    }
    line += (line.size() > indent.size() ? " " : "") + word;
  };
  for (const ParameterInfo& p : parameterInfo()) {
    const double value = valueOf(p, defaults);
    add("[--" + std::string(p.name) + " " +
        (p.integer || value == std::floor(value) ? std::to_string(long(value)) : show(value)) + "]");
  }
  add("[--method motionseg|paper]");
  add("[--without NAME,...]");
  return out + line;
}

}  // namespace motionseg
