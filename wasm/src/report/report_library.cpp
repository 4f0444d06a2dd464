// JSON about a library and a named take (report_library.h).
#include "motionseg/report/report_library.h"

#include <cmath>
#include <set>

namespace motionseg {
namespace {

nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

// What names a segment (library.h Library): the threshold, the nearest ratio and the loose pair.
nlohmann::json namingRuleJson(const Library& library) {
  return {{"threshold", finiteOrNull(library.threshold)},
          {"nearest_ratio", library.nearestRatio},
          {"loose_ratio", library.looseRatio},
          {"loose_distance", library.looseDistance}};
}

nlohmann::json behaviourJson(const Library& library, int b) {
  const Behaviour& behaviour = library.behaviours[std::size_t(b)];
  return {{"id", b},
          {"name", behaviour.name.empty() ? nlohmann::json() : nlohmann::json(behaviour.name)},
          {"label", behaviourLabel(library, b)},
          {"colour", behaviour.colour}};
}

}  // namespace

nlohmann::json librarySummaryJson(const Library& library) {
  nlohmann::json behaviours = nlohmann::json::array();
  for (int b = 0; b < int(library.behaviours.size()); ++b) {
    nlohmann::json entry = behaviourJson(library, b);
    int segments = 0;
    double seconds = 0;
    std::set<int> takes;
    for (const LibrarySegment& s : library.segments)
      if (s.behaviour == b) {
        ++segments;
        takes.insert(s.take);
        const double fps = library.takes[std::size_t(s.take)].fps;
        if (fps > 0) seconds += (s.end - s.start) / fps;
      }
    entry["segments"] = segments;
    entry["takes"] = int(takes.size());
    entry["seconds"] = seconds;
    behaviours.push_back(entry);
  }
  nlohmann::json takes = nlohmann::json::array();
  for (const LibraryTake& t : library.takes) takes.push_back({{"name", t.name}, {"frames", t.frames}, {"fps", t.fps}});
  nlohmann::json out = namingRuleJson(library);
  out["takes"] = takes;
  out["behaviours"] = behaviours;
  return out;
}

nlohmann::json namedSegmentsJson(const Library& library, const std::vector<NamedSegment>& named) {
  nlohmann::json behaviours = nlohmann::json::array(), segments = nlohmann::json::array();
  for (int b = 0; b < int(library.behaviours.size()); ++b) behaviours.push_back(behaviourJson(library, b));
  for (const NamedSegment& n : named)
    segments.push_back({{"start", n.start},
                        {"end", n.end},
                        {"behaviour", n.behaviour >= 0 ? nlohmann::json(n.behaviour) : nlohmann::json()},
                        {"label", behaviourLabel(library, n.behaviour)},
                        {"nearest", n.nearest >= 0 ? nlohmann::json(n.nearest) : nlohmann::json()},
                        {"distance", finiteOrNull(n.distance)},
                        {"ratio", n.ratio}});
  nlohmann::json out = namingRuleJson(library);
  out["behaviours"] = behaviours;
  out["segments"] = segments;
  return out;
}

std::vector<TruthSegment> namedStretches(const Library& library, const std::vector<NamedSegment>& named) {
  std::vector<TruthSegment> out;
  for (const NamedSegment& n : named) {
    TruthSegment t;
    t.start = n.start;
    t.end = n.end;
    t.label = n.behaviour >= 0 ? behaviourLabel(library, n.behaviour) : "";
    out.push_back(t);
  }
  return out;
}

std::vector<std::string> libraryNames(const Library& library) {
  std::vector<std::string> names;
  for (const Behaviour& b : library.behaviours)
    if (!b.name.empty()) names.push_back(b.name);
  return names;
}

nlohmann::json nameScoresJson(const NameScores& scores) {
  return {{"accuracy", scores.accuracy},
          {"known_accuracy", scores.knownAccuracy},
          {"unknown_accuracy", scores.unknownAccuracy},
          {"known_frames", scores.knownFrames},
          {"unknown_frames", scores.unknownFrames}};
}

}  // namespace motionseg
