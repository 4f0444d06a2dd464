// The behaviour library's file (docs/library.md): JSON, versioned.
//
// {format: "motionseg behaviour library", version: 3, context_seconds, rows: [context row
//  names], scale: [per row], threshold (null: none), nearest_ratio, loose_ratio,
//  loose_distance, takes: [{name, frames, fps}],
//  behaviours: [{name, colour}], segments: [{take, start, end, behaviour, count, mean:[],
//  variance:[]}]}. Frames are ORIGINAL frames, 0-based, end exclusive. A behaviour's model is
// the pooled moments of its segments, computed when read, so it cannot disagree with them. A
// file of version 2 (no loose_ratio, loose_distance) is read with its naming learnt again from
// its segments (library.h learnNaming); version 1 is refused.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "motionseg/library/library.h"

namespace motionseg {

nlohmann::json libraryToJson(const Library& library);

// Reads a library file's text. Throws InputError(fileName, line, ...) on text that is not JSON
// (the line of the fault), on another format, on a version this build does not read (a newer
// file names its version and this build's), on frames described otherwise than this build
// describes them (context rows or window), and on any field missing, of the wrong type or out
// of range (its path, as in "segments[3].mean").
Library libraryFromText(std::string_view text, const std::string& fileName);

}  // namespace motionseg
