// JSON about a behaviour library and a take named by one (library.h), printed by the CLI and
// returned by the module alike.
#pragma once
#include <nlohmann/json.hpp>

#include "motionseg/evaluation/metrics.h"
#include "motionseg/library/library.h"

namespace motionseg {

// {threshold (null: none), takes, behaviours:[{id, name (null: unnamed), label, colour,
//  segments, takes, seconds}]}: what a library holds, without its moments.
nlohmann::json librarySummaryJson(const Library& library);

// {threshold, behaviours:[{id, name, label, colour}], segments:[{start, end, behaviour (null:
//  unknown), label ("unknown" for none), nearest, distance}]}: one take named by the library.
nlohmann::json namedSegmentsJson(const Library& library, const std::vector<NamedSegment>& named);

// The named segments as labelled stretches: the behaviour's label, "" where unknown (for
// evaluateNames, metrics.h; the CSV writes "unknown").
std::vector<TruthSegment> namedStretches(const Library& library, const std::vector<NamedSegment>& named);

// The names the library can give (its named behaviours).
std::vector<std::string> libraryNames(const Library& library);

// {accuracy, known_accuracy, unknown_accuracy, known_frames, unknown_frames}
nlohmann::json nameScoresJson(const NameScores& scores);

}  // namespace motionseg
