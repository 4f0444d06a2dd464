// The behaviour library (library.h): take contexts, moments, distances, the threshold, building,
// merging and applying.
#include "motionseg/library/library.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <utility>

#include "motionseg/error.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/features.h"
#include "motionseg/segmentation/linking.h"

namespace motionseg {
namespace {

// namingDistance's fraction of rows (library.h). Swept from 0.5 to 1 on the tuning half's carry
// and subject 86's open set (docs/library.md): 0.6-0.75 hold the open set, 0.9 and 1 lose it.
constexpr double kNamingRowsKept = 0.75;

// The nearest ratio is at least the one under which at most this share (by frames) of the
// library's own segments lie when their behaviour is left out (learnNaming): the share of a
// behaviour it has not seen that it names anyway. Swept 0.05-0.3 on the tuning half's carry and
// subject 86's open set; 0.1 is the largest that keeps the open set (docs/library.md).
constexpr double kUnseenNamedShare = 0.1;
// The loose ratio and distance (learnNaming): the share of a behaviour it has not seen that the
// library would name by either alone. Together they name less of it: a far segment is not named
// by a loose ratio. Swept 0.3-0.6 on the tuning half's carry and subject 86's open set: 0.4 and
// 0.5 name as many frames right, and at 0.6 the open set's unknown frames get names
// (docs/library.md).
constexpr double kLooseNamedShare = 0.4;

// A named segment is decoded against the library before it is named part by part
// (applyLibrary): a switch of behaviour costs what a frame's misfit to its nearest behaviour
// typically comes to over this long, the shortest of HDM05's actions. Swept 0.1-1 s on the
// carries' tuning joins (docs/library.md): 0.5 best on the 10, as good as 1 s on the 60, 0.1 and 1
// within 0.015.
constexpr double kDecodeSwitchSeconds = 0.5;

// Frames a second the library samples: the timing reduction's rate (reduction.h), plenty for
// contexts that are means over a second.
constexpr double kSampleRate = 30.0;
// The UI's palette (web/src/app/colors.ts PALETTE without its grey), then golden-angle hues.
constexpr const char* kPalette[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9",
                                    "#d55e00", "#f0e442", "#8c564b", "#9467bd", "#bcbd22",
                                    "#17becf", "#ff9896", "#98df8a", "#c5b0d5", "#c49c94"};
constexpr int kPaletteSize = int(sizeof(kPalette) / sizeof(kPalette[0]));

std::string colourOf(int index) {
  if (index < kPaletteSize) return kPalette[index];
  // HSL(h, 65 %, 50 %) to RGB.
  const double h = std::fmod(index * 137.508, 360.0) / 60.0, c = 0.65, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (h < 1)
    r = c, g = x;
  else if (h < 2)
    r = x, g = c;
  else if (h < 3)
    g = c, b = x;
  else if (h < 4)
    g = x, b = c;
  else if (h < 5)
    r = x, b = c;
  else
    r = c, b = x;
  const double m = 0.5 - c / 2;
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround((r + m) * 255)), int(std::lround((g + m) * 255)),
                int(std::lround((b + m) * 255)));
  return text;
}

// Fills behaviours' moments and default colours from the segments' behaviour ids.
void poolBehaviours(Library& library, const std::vector<std::string>& names) {
  int count = 0;
  for (const LibrarySegment& s : library.segments) count = std::max(count, s.behaviour + 1);
  library.behaviours.assign(std::size_t(count), {});
  for (int b = 0; b < count; ++b) {
    library.behaviours[std::size_t(b)].colour = colourOf(b);
    if (std::size_t(b) < names.size()) library.behaviours[std::size_t(b)].name = names[std::size_t(b)];
  }
  for (const LibrarySegment& s : library.segments) library.behaviours[std::size_t(s.behaviour)].moments.add(s.moments);
}

// Every segment compared with every behaviour but its own.
std::vector<std::vector<int>> everyBehaviour(std::size_t segments, int behaviours) {
  std::vector<int> all(static_cast<std::size_t>(behaviours));
  std::iota(all.begin(), all.end(), 0);
  return std::vector<std::vector<int>>(segments, all);
}

std::vector<double> libraryScale(const std::vector<TakeSegments>& takes) {
  // Pooled over every sampled frame of every take.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kLibraryRows), squares = Eigen::VectorXd::Zero(kLibraryRows);
  double count = 0;
  for (const TakeSegments& t : takes) {
    sum += t.context.context.rowwise().sum();
    squares += t.context.context.array().square().matrix().rowwise().sum();
    count += double(t.context.context.cols());
  }
  std::vector<double> scale(std::size_t(kLibraryRows), 1.0);
  if (count < 2) return scale;
  for (int r = 0; r < kLibraryRows; ++r) {
    const double mean = sum(r) / count, variance = squares(r) / count - mean * mean;
    if (variance > 1e-12) scale[std::size_t(r)] = std::sqrt(variance);
  }
  return scale;
}

}  // namespace

TakeContext describeTake(const Motion& motion) {
  FeatureOptions options;
  options.splices = SpliceOptions{};
  const KeyJoints keys = resolveKeyJoints(motion);
  const RawFeatures raw = extractRawFeatures(motion, keys, options);
  Eigen::MatrixXd context = contextFeatures(raw, motion.fps, kLibraryContextSeconds, kLibraryPositions);
  // Centre distances as fractions of their chain's length (the bones from the root to the key
  // joint's tip, stretched out), not of the body's height: performers of other proportions
  // then agree on a pose (an arm hanging straight is about 1 for everyone).
  for (int k = 0; k < kKeyJointCount; ++k) {
    double chain = motion.joints[std::size_t(keys.joint[std::size_t(k)])].tip.norm();
    for (int j = keys.joint[std::size_t(k)]; j > 0; j = motion.joints[std::size_t(j)].parent)
      chain += motion.joints[std::size_t(j)].offset.norm();
    const double fraction = chain / raw.bodyHeight;
    if (fraction > 0 && std::isfinite(fraction)) context.row(k) /= fraction;
  }
  TakeContext take;
  take.frameCount = int(context.cols());
  take.fps = motion.fps;
  const int step = std::max(1, int(std::lround(motion.fps / kSampleRate)));
  for (int f = 0; f < take.frameCount; f += step) take.frames.push_back(f);
  take.context.resize(kLibraryRows, Eigen::Index(take.frames.size()));
  for (std::size_t i = 0; i < take.frames.size(); ++i) take.context.col(Eigen::Index(i)) = context.col(take.frames[i]);
  return take;
}

namespace {

// The take's sampled columns that fall in frames [start, end): [first, second).
std::pair<Eigen::Index, Eigen::Index> sampledColumns(const TakeContext& take, int start, int end) {
  const auto column = [&](int frame) {
    return Eigen::Index(std::lower_bound(take.frames.begin(), take.frames.end(), frame) - take.frames.begin());
  };
  return {column(start), column(end)};
}

// The library's scale as the divisor of a context column.
Eigen::ArrayXd scaleDivisor(const std::vector<double>& scale) {
  return Eigen::Map<const Eigen::VectorXd>(scale.data(), Eigen::Index(scale.size())).array();
}

}  // namespace

Moments momentsOf(const TakeContext& take, const std::vector<double>& scale, int start, int end) {
  if (take.frames.empty()) return {};
  auto [from, to] = sampledColumns(take, start, end);
  // A segment shorter than the sampling step still has a frame: the first sampled at or after its
  // start (the take's last, past it).
  if (to <= from) {
    from = std::max<Eigen::Index>(0, std::min<Eigen::Index>(from, Eigen::Index(take.frames.size()) - 1));
    to = from + 1;
  }
  const Eigen::MatrixXd scaled =
      (take.context.middleCols(from, to - from).array().colwise() / scaleDivisor(scale)).matrix();
  return momentsOfColumns(scaled, {}, 0, int(to - from));
}

std::vector<Segment> segmentsOfLabels(const std::vector<TruthSegment>& truth, std::vector<std::string>& names) {
  names.clear();
  std::vector<Segment> out;
  for (const TruthSegment& t : truth) {
    auto it = std::find(names.begin(), names.end(), t.label);
    if (it == names.end()) it = names.insert(names.end(), t.label);
    out.push_back({t.start, t.end, int(it - names.begin())});
  }
  return out;
}

Library buildLibrary(const std::vector<TakeSegments>& takes) {
  if (takes.empty()) throw InputError("library", 0, "no takes to build a library from");
  const auto isLabelled = [](const TakeSegments& t) { return !t.names.empty(); };
  const bool labelled = std::all_of(takes.begin(), takes.end(), isLabelled);
  if (!labelled && std::any_of(takes.begin(), takes.end(), isLabelled))
    throw InputError("library", 0, "some takes are labelled and some are not: give labels for all of them or none");
  Library library;
  library.scale = libraryScale(takes);
  // Every take's segments, with the behaviour they begin in: a name's, or a take's cluster's.
  std::vector<std::string> names;
  std::vector<int> group, takeOf;
  std::vector<Moments> moments;
  int groups = 0;
  for (std::size_t t = 0; t < takes.size(); ++t) {
    const TakeSegments& take = takes[t];
    library.takes.push_back(take.take);
    std::map<int, int> groupOfCluster;
    for (const Segment& s : take.segments) {
      if (s.end <= s.start || s.start < 0 || s.end > take.context.frameCount) continue;
      int g;
      if (labelled) {
        const std::string& name = take.names.at(std::size_t(s.cluster));
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) it = names.insert(names.end(), name);
        g = int(it - names.begin());
      } else {
        g = groupOfCluster.emplace(s.cluster, groups + int(groupOfCluster.size())).first->second;
      }
      group.push_back(g);
      takeOf.push_back(int(t));
      moments.push_back(momentsOf(take.context, library.scale, s.start, s.end));
      library.segments.push_back({int(t), s.start, s.end, g, moments.back()});
    }
    groups += int(groupOfCluster.size());
  }
  if (library.segments.empty()) throw InputError("library", 0, "the takes have no segments to build a library from");
  if (labelled) {
    // A segment is compared with every other name.
    library.threshold = separatingThreshold(moments, group, everyBehaviour(moments.size(), int(names.size())));
  } else {
    // Each take's clusters are distinct behaviours by its segmentation.
    group = linkParts(moments, group, takeOf, 0, &library.threshold);
    for (std::size_t s = 0; s < group.size(); ++s) library.segments[s].behaviour = group[s];
  }
  poolBehaviours(library, names);
  learnNaming(library);
  return library;
}

Library mergeLibraries(const Library& a, const Library& b) {
  if (a.scale.size() != b.scale.size() || a.scale.size() != std::size_t(kLibraryRows))
    throw InputError("library", 0, "the libraries describe frames differently (another number of context rows)");
  Library out;
  // The pooled scale: each library's frames at its own scale, weighted by their count.
  double countA = 0, countB = 0;
  for (const LibrarySegment& s : a.segments) countA += s.moments.count;
  for (const LibrarySegment& s : b.segments) countB += s.moments.count;
  out.scale.resize(a.scale.size());
  for (std::size_t r = 0; r < a.scale.size(); ++r) {
    const double total = std::max(1.0, countA + countB);
    out.scale[r] = std::sqrt((countA * a.scale[r] * a.scale[r] + countB * b.scale[r] * b.scale[r]) / total);
  }
  // Each segment's moments at the pooled scale.
  std::vector<int> group, takeOf;
  std::vector<Moments> moments;
  std::vector<std::string> names;
  // which: 0 for a, 1 for b; a library's own behaviours are distinct (never linked together).
  auto addLibrary = [&](const Library& lib, int which, int groupOffset, int takeOffset) {
    const Eigen::ArrayXd ratio =
        Eigen::Map<const Eigen::VectorXd>(lib.scale.data(), Eigen::Index(lib.scale.size())).array() /
        Eigen::Map<const Eigen::VectorXd>(out.scale.data(), Eigen::Index(out.scale.size())).array();
    for (const LibraryTake& t : lib.takes) out.takes.push_back(t);
    for (const LibrarySegment& s : lib.segments) {
      LibrarySegment copy = s;
      copy.take += takeOffset;
      copy.moments.mean = (s.moments.mean.array() * ratio).matrix();
      copy.moments.variance = (s.moments.variance.array() * ratio.square()).matrix();
      const std::string& name = lib.behaviours[std::size_t(s.behaviour)].name;
      int g = groupOffset + s.behaviour;
      if (!name.empty()) {
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
          names.push_back(name);
          it = names.end() - 1;
        }
        g = -1 - int(it - names.begin());  // named: joined by name below
      }
      group.push_back(g);
      takeOf.push_back(which);
      moments.push_back(copy.moments);
      out.segments.push_back(std::move(copy));
    }
  };
  addLibrary(a, 0, 0, 0);
  addLibrary(b, 1, int(a.behaviours.size()), int(a.takes.size()));
  // Named behaviours first (in order of their names), then the unnamed in order of appearance.
  const int named = int(names.size());
  std::map<int, int> renumber;
  for (int& g : group) {
    if (g < 0) {
      g = -1 - g;
    } else {
      const auto [it, added] = renumber.emplace(g, named + int(renumber.size()));
      g = it->second;
    }
  }
  const int groups = named + int(renumber.size());
  // The threshold from both libraries' own behaviours, as built; then the unnamed linked.
  out.threshold = separatingThreshold(moments, group, everyBehaviour(moments.size(), groups));
  // Named behaviours share a "take" of their own, so that no two names are joined; an unnamed
  // behaviour of either library may join a name.
  std::vector<int> linkTake = takeOf;
  for (std::size_t s = 0; s < group.size(); ++s)
    if (group[s] < named) linkTake[s] = 2;
  std::vector<int> linked = linkClusters(moments, group, linkTake, out.threshold);
  for (std::size_t s = 0; s < linked.size(); ++s) out.segments[s].behaviour = linked[s];
  // linkClusters renumbers by first appearance; the names follow their first segment.
  std::vector<std::string> linkedNames(static_cast<std::size_t>(groups));
  for (std::size_t s = 0; s < group.size(); ++s)
    if (group[s] < named) linkedNames[std::size_t(linked[s])] = names[std::size_t(group[s])];
  poolBehaviours(out, linkedNames);
  learnNaming(out);
  return out;
}

std::vector<std::vector<Segment>> segmentsOfTakes(const Library& library) {
  std::vector<std::vector<Segment>> out(library.takes.size());
  for (const LibrarySegment& s : library.segments) out[std::size_t(s.take)].push_back({s.start, s.end, s.behaviour});
  return out;
}

void renameBehaviour(Library& library, int behaviour, const std::string& name) {
  if (behaviour < 0 || std::size_t(behaviour) >= library.behaviours.size())
    throw InputError("library", 0, "no behaviour " + std::to_string(behaviour + 1) + " to rename");
  for (std::size_t b = 0; b < library.behaviours.size(); ++b)
    if (!name.empty() && int(b) != behaviour && library.behaviours[b].name == name)
      throw InputError("library", 0, "a behaviour is already called \"" + name + "\": join the two instead");
  library.behaviours[std::size_t(behaviour)].name = name;
}

void joinBehaviours(Library& library, int keep, int other) {
  const int count = int(library.behaviours.size());
  if (keep < 0 || other < 0 || keep >= count || other >= count || keep == other)
    throw InputError("library", 0, "expected two different behaviours to join");
  Behaviour& kept = library.behaviours[std::size_t(keep)];
  if (kept.name.empty()) kept.name = library.behaviours[std::size_t(other)].name;
  kept.moments.add(library.behaviours[std::size_t(other)].moments);
  library.behaviours.erase(library.behaviours.begin() + other);
  for (LibrarySegment& s : library.segments) {
    if (s.behaviour == other) s.behaviour = keep;
    if (s.behaviour > other) --s.behaviour;
  }
  learnNaming(library);
}

double namingDistance(const Moments& segment, const Moments& behaviour) {
  return momentsDistance(segment, behaviour, kNamingRowsKept);
}

namespace {
// The nearest and the next nearest of behaviours, by namingDistance; `skip` left out.
struct Nearest {
  int behaviour = -1;
  double distance = std::numeric_limits<double>::infinity(), next = std::numeric_limits<double>::infinity();
  // 1 without a next: no nearer than anything else.
  double ratio() const { return std::isfinite(next) && next > 0 ? distance / next : 1.0; }
};
Nearest nearestOf(const Moments& m, const std::vector<Behaviour>& behaviours, int skip = -1) {
  Nearest n;
  for (std::size_t b = 0; b < behaviours.size(); ++b) {
    if (int(b) == skip) continue;
    const double d = namingDistance(m, behaviours[b].moments);
    if (d < n.distance)
      n.next = n.distance, n.distance = d, n.behaviour = int(b);
    else if (d < n.next)
      n.next = d;
  }
  return n;
}
}  // namespace

namespace {

// The first value (in order) at which `share` of the samples' weight is reached; ties go lighter
// first. samples: not empty.
double weightedQuantile(std::vector<SeparationSample> samples, double share) {
  std::sort(samples.begin(), samples.end(), [](const SeparationSample& a, const SeparationSample& b) {
    return a.value < b.value || (a.value == b.value && a.weight < b.weight);
  });
  double total = 0, below = 0;
  for (const SeparationSample& x : samples) total += x.weight;
  for (const SeparationSample& x : samples)
    if ((below += x.weight) >= share * total) return x.value;
  return samples.back().value;
}

}  // namespace

void learnNaming(Library& library) {
  library.nearestRatio = library.looseRatio = library.looseDistance = 0;
  // The library's own segments, each against its own behaviour (without it) and, its behaviour
  // left out, as one the library has not seen: the nearest other's ratio and distance.
  std::vector<SeparationSample> ratios, unseenDistances;
  for (std::size_t s = 0; s < library.segments.size(); ++s) {
    const LibrarySegment& segment = library.segments[s];
    Moments rest;
    for (std::size_t t = 0; t < library.segments.size(); ++t)
      if (t != s && library.segments[t].behaviour == segment.behaviour) rest.add(library.segments[t].moments);
    const Nearest others = nearestOf(segment.moments, library.behaviours, segment.behaviour);
    const double own = namingDistance(segment.moments, rest);
    const double weight = segment.moments.count;
    if (std::isfinite(own) && std::isfinite(others.distance) && others.distance > 0)
      ratios.push_back({own / others.distance, weight, true});
    if (std::isfinite(others.next) && others.next > 0) {
      ratios.push_back({others.distance / others.next, weight, false});
      unseenDistances.push_back(
          {momentsDistance(segment.moments, library.behaviours[std::size_t(others.behaviour)].moments), weight, false});
    }
  }
  // The unseen side: the samples not of a segment against its own behaviour.
  std::vector<SeparationSample> unseenRatios;
  std::copy_if(ratios.begin(), ratios.end(), std::back_inserter(unseenRatios),
               [](const SeparationSample& x) { return !x.own; });
  if (unseenRatios.empty() || unseenRatios.size() == ratios.size()) return;  // a side without samples
  library.nearestRatio = std::max(bestSeparation(std::move(ratios)), weightedQuantile(unseenRatios, kUnseenNamedShare));
  library.looseRatio = std::max(library.nearestRatio, weightedQuantile(unseenRatios, kLooseNamedShare));
  const double distance = weightedQuantile(std::move(unseenDistances), kLooseNamedShare);
  library.looseDistance = std::isfinite(library.threshold) ? std::max(library.threshold, distance) : distance;
}

namespace {

// Frames [start, end) of a take given the nearest behaviour, or none (applyLibrary's rule).
NamedSegment nameStretch(const Library& library, const TakeContext& take, int start, int end) {
  const Moments m = momentsOf(take, library.scale, start, end);
  const Nearest n = nearestOf(m, library.behaviours);
  NamedSegment named{start, end, -1, n.behaviour, n.distance, n.ratio()};
  // Within the distance that links behaviours, or clearly nearer than the next behaviour, or
  // nearer it and no farther than the library's segments are from behaviours not their own.
  const double distance = n.behaviour >= 0 ? momentsDistance(m, library.behaviours[std::size_t(n.behaviour)].moments)
                                           : std::numeric_limits<double>::infinity();
  const bool near = n.behaviour >= 0 && (named.ratio < library.nearestRatio || distance <= library.threshold ||
                                         (named.ratio < library.looseRatio && distance <= library.looseDistance));
  named.behaviour = near ? n.behaviour : -1;
  return named;
}

// Where the library's behaviours change inside frames [start, end) of a take: its sampled frames
// decoded against the behaviours (leastMisfitPath), each frame's misfit to a behaviour its
// momentsDistance squared (the frame's context alone, over every row: naming's three quarters of
// the rows cut about as well at five times the cost), a switch costing kDecodeSwitchSeconds of
// the median misfit of the stretch's frames to their nearest behaviour. Original frames,
// ascending.
std::vector<int> behaviourChanges(const Library& library, const TakeContext& take, int start, int end) {
  const auto [first, last] = sampledColumns(take, start, end);
  const int n = int(last - first), k = int(library.behaviours.size());
  if (n < 2 || k < 2 || !(take.fps > 0) || take.frameCount <= 0) return {};
  const Eigen::ArrayXd divisor = scaleDivisor(library.scale);
  std::vector<double> misfit(std::size_t(n) * std::size_t(k)), nearest(static_cast<std::size_t>(n));
  Moments frame;
  frame.count = 1;
  frame.variance = Eigen::VectorXd::Zero(take.context.rows());
  for (int i = 0; i < n; ++i) {
    frame.mean = (take.context.col(first + i).array() / divisor).matrix();
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < k; ++b) {
      const double d = momentsDistance(frame, library.behaviours[std::size_t(b)].moments);
      const double fit = std::isfinite(d) ? d * d : std::numeric_limits<double>::max() / 4;
      misfit[std::size_t(i) * std::size_t(k) + std::size_t(b)] = fit;
      best = std::min(best, fit);
    }
    nearest[std::size_t(i)] = best;
  }
  std::nth_element(nearest.begin(), nearest.begin() + n / 2, nearest.end());
  const double samplesPerSecond = double(take.frames.size()) / (take.frameCount / take.fps);
  const std::vector<double> cutCost(static_cast<std::size_t>(n),
                                    kDecodeSwitchSeconds * samplesPerSecond * nearest[std::size_t(n / 2)]);
  const std::vector<int> state = leastMisfitPath(misfit, k, cutCost);
  std::vector<int> changes;
  for (int i = 1; i < n; ++i)
    if (state[std::size_t(i)] != state[std::size_t(i - 1)]) changes.push_back(take.frames[std::size_t(first + i)]);
  return changes;
}

}  // namespace

std::vector<NamedSegment> applyLibrary(const Library& library, const TakeContext& take,
                                       const std::vector<Segment>& segments, const std::vector<Segment>& finer) {
  std::vector<NamedSegment> out;
  const auto add = [&](NamedSegment named) {
    if (!out.empty() && named.behaviour >= 0 && out.back().behaviour == named.behaviour) {
      // Joined: the distance of the two together.
      NamedSegment& last = out.back();
      last.end = named.end;
      const Moments both = momentsOf(take, library.scale, last.start, last.end);
      const Nearest joined = nearestOf(both, library.behaviours);
      if (joined.behaviour == named.behaviour) {
        last.distance = joined.distance;
        last.ratio = joined.ratio();
      } else {
        last.distance = namingDistance(both, library.behaviours[std::size_t(named.behaviour)].moments);
      }
      return;
    }
    out.push_back(named);
  };
  for (const Segment& s : segments) {
    const NamedSegment named = nameStretch(library, take, s.start, s.end);
    // A named segment may hold two behaviours the take's own clusters did not tell apart: it is
    // cut where the library's behaviours change, a part the library does not know alone keeping
    // the segment's name (what is unknown is decided on the take's segments). An unknown one may
    // hold two that the take's later steps joined: it is cut where its finer segments begin.
    std::vector<int> ends;
    if (named.behaviour >= 0)
      ends = behaviourChanges(library, take, s.start, s.end);
    else
      for (const Segment& f : finer)
        if (f.start > s.start && f.start < s.end) ends.push_back(f.start);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    ends.push_back(s.end);
    // Unknown parts of one segment side by side are one stretch again, its numbers those of the
    // whole stretch (named once, when the run ends).
    std::optional<NamedSegment> unknownRun;
    bool runJoined = false;
    const auto endUnknownRun = [&] {
      if (!unknownRun) return;
      if (runJoined) {
        unknownRun = nameStretch(library, take, unknownRun->start, unknownRun->end);
        unknownRun->behaviour = -1;
      }
      out.push_back(*unknownRun);
      unknownRun.reset();
      runJoined = false;
    };
    int from = s.start;
    for (int to : ends) {
      NamedSegment part = ends.size() == 1 ? named : nameStretch(library, take, from, to);
      if (part.behaviour < 0 && named.behaviour >= 0) part.behaviour = named.behaviour;  // its own numbers
      if (part.behaviour >= 0) {
        endUnknownRun();
        add(part);
      } else if (unknownRun) {
        unknownRun->end = to;
        runJoined = true;
      } else {
        unknownRun = part;
      }
      from = to;
    }
    endUnknownRun();
  }
  return out;
}

std::string behaviourLabel(const Library& library, int behaviour) {
  if (behaviour < 0 || std::size_t(behaviour) >= library.behaviours.size()) return "unknown";
  const std::string& name = library.behaviours[std::size_t(behaviour)].name;
  return name.empty() ? "behaviour " + std::to_string(behaviour + 1) : name;
}

}  // namespace motionseg
