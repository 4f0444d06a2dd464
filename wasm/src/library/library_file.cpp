// The behaviour library's file (library_file.h).
#include "motionseg/library/library_file.h"

#include <algorithm>
#include <cmath>

#include "motionseg/error.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {
namespace {

constexpr const char* kFormat = "motionseg behaviour library";

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

// Reads the fields of one library file, each fault an InputError naming the field's path.
class Reader {
 public:
  explicit Reader(std::string fileName) : file_(std::move(fileName)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(file_, 0, path + ": " + what);
  }
  const nlohmann::json& field(const nlohmann::json& object, const char* key, const std::string& path) const {
    if (!object.is_object()) fail(path, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(path + "." + key, "missing");
    return *it;
  }
  double number(const nlohmann::json& value, const std::string& path, double lo, double hi) const {
    if (!value.is_number()) fail(path, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(path, "expected a number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return x;
  }
  int integer(const nlohmann::json& value, const std::string& path, long lo, long hi) const {
    if (!value.is_number_integer()) fail(path, "expected a whole number");
    const long long x = value.get<long long>();
    if (x < lo || x > hi)
      fail(path, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return int(x);
  }
  std::string text(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, "expected a string");
    return value.get<std::string>();
  }
  const nlohmann::json& array(const nlohmann::json& value, const std::string& path, std::size_t size = 0) const {
    if (!value.is_array()) fail(path, "expected an array");
    if (size && value.size() != size)
      fail(path, "expected " + std::to_string(size) + " entries, found " + std::to_string(value.size()));
    return value;
  }
  Eigen::VectorXd vector(const nlohmann::json& value, const std::string& path, double lo) const {
    array(value, path, std::size_t(kLibraryRows));
    Eigen::VectorXd v(kLibraryRows);
    for (int r = 0; r < kLibraryRows; ++r)
      v(r) = number(value[std::size_t(r)], path + "[" + std::to_string(r) + "]", lo, 1e12);
    return v;
  }

 private:
  std::string file_;
};

int lineOfByte(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(byte), '\n'));
}

}  // namespace

nlohmann::json libraryToJson(const Library& library) {
  nlohmann::json takes = nlohmann::json::array(), behaviours = nlohmann::json::array(),
                 segments = nlohmann::json::array();
  for (const LibraryTake& t : library.takes) takes.push_back({{"name", t.name}, {"frames", t.frames}, {"fps", t.fps}});
  for (const Behaviour& b : library.behaviours) behaviours.push_back({{"name", b.name}, {"colour", b.colour}});
  for (const LibrarySegment& s : library.segments)
    segments.push_back({{"take", s.take},
                        {"start", s.start},
                        {"end", s.end},
                        {"behaviour", s.behaviour},
                        {"count", s.moments.count},
                        {"mean", vectorJson(s.moments.mean)},
                        {"variance", vectorJson(s.moments.variance)}});
  return {{"format", kFormat},
          {"version", Library::kVersion},
          {"context_seconds", kLibraryContextSeconds},
          {"rows", contextRowNames(kLibraryPositions)},
          {"scale", library.scale},
          {"threshold", std::isfinite(library.threshold) ? nlohmann::json(library.threshold) : nlohmann::json()},
          {"nearest_ratio", library.nearestRatio},
          {"loose_ratio", library.looseRatio},
          {"loose_distance", library.looseDistance},
          {"takes", takes},
          {"behaviours", behaviours},
          {"segments", segments}};
}

Library libraryFromText(std::string_view text, const std::string& fileName) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(fileName, lineOfByte(text, error.byte > 0 ? error.byte - 1 : 0),
                     "not a library file: the JSON does not parse (" + std::string(error.what()) + ")");
  }
  const Reader read(fileName);
  if (!json.is_object() || !json.contains("format") || json["format"] != kFormat)
    throw InputError(fileName, 0, std::string("not a library file: expected \"format\": \"") + kFormat + "\"");
  const nlohmann::json& version = read.field(json, "version", "library");
  if (!version.is_number_integer()) read.fail("version", "expected a whole number");
  if (version.get<long long>() > Library::kVersion)
    throw InputError(fileName, 0,
                     "a library of version " + std::to_string(version.get<long long>()) +
                         ", written by a newer motionseg; this one reads version " + std::to_string(Library::kVersion) +
                         ": update motionseg or build the library again");
  if (version.get<long long>() < 1) read.fail("version", "expected 1 or more");
  // Version 2 lacks the loose ratio and distance: learnt again from its segments when read.
  const bool learnAgain = version.get<long long>() == 2;
  if (version.get<long long>() < 2)
    throw InputError(fileName, 0,
                     "a library of version " + std::to_string(version.get<long long>()) +
                         ", written by an older motionseg that described frames without the body-frame positions "
                         "this one names by: build it again from its takes");
  const double seconds = read.number(read.field(json, "context_seconds", "library"), "context_seconds", 0, 1e6);
  const std::vector<std::string> rows = contextRowNames(kLibraryPositions);
  const nlohmann::json& rowsJson = read.array(read.field(json, "rows", "library"), "rows");
  if (seconds != kLibraryContextSeconds || rowsJson != nlohmann::json(rows))
    throw InputError(fileName, 0,
                     "this library describes frames otherwise than this motionseg does (its context rows or window "
                     "differ): build it again from its takes");
  Library library;
  const nlohmann::json& scale = read.array(read.field(json, "scale", "library"), "scale", rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double s = read.number(scale[r], "scale[" + std::to_string(r) + "]", 0, 1e12);
    if (!(s > 0)) read.fail("scale[" + std::to_string(r) + "]", "expected a number greater than 0");
    library.scale.push_back(s);
  }
  const nlohmann::json& threshold = read.field(json, "threshold", "library");
  library.threshold =
      threshold.is_null() ? std::numeric_limits<double>::infinity() : read.number(threshold, "threshold", 0, 1e12);
  library.nearestRatio = read.number(read.field(json, "nearest_ratio", "library"), "nearest_ratio", 0, 1e12);
  if (!learnAgain) {
    library.looseRatio = read.number(read.field(json, "loose_ratio", "library"), "loose_ratio", 0, 1e12);
    library.looseDistance = read.number(read.field(json, "loose_distance", "library"), "loose_distance", 0, 1e12);
  }
  const nlohmann::json& takes = read.array(read.field(json, "takes", "library"), "takes");
  for (std::size_t t = 0; t < takes.size(); ++t) {
    const std::string path = "takes[" + std::to_string(t) + "]";
    library.takes.push_back({read.text(read.field(takes[t], "name", path), path + ".name"),
                             read.integer(read.field(takes[t], "frames", path), path + ".frames", 0, kMaxFrames),
                             read.number(read.field(takes[t], "fps", path), path + ".fps", 0, kMaxFrameRate)});
  }
  const nlohmann::json& behaviours = read.array(read.field(json, "behaviours", "library"), "behaviours");
  for (std::size_t b = 0; b < behaviours.size(); ++b) {
    const std::string path = "behaviours[" + std::to_string(b) + "]";
    Behaviour behaviour;
    behaviour.name = read.text(read.field(behaviours[b], "name", path), path + ".name");
    behaviour.colour = read.text(read.field(behaviours[b], "colour", path), path + ".colour");
    const std::string& c = behaviour.colour;
    if (c.size() != 7 || c[0] != '#' ||
        !std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); }))
      read.fail(path + ".colour", "expected a colour as #rrggbb");
    library.behaviours.push_back(std::move(behaviour));
  }
  const nlohmann::json& segments = read.array(read.field(json, "segments", "library"), "segments");
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::string path = "segments[" + std::to_string(s) + "]";
    const nlohmann::json& e = segments[s];
    LibrarySegment segment;
    segment.take = read.integer(read.field(e, "take", path), path + ".take", 0, long(library.takes.size()) - 1);
    const int frames = library.takes[std::size_t(segment.take)].frames;
    segment.start = read.integer(read.field(e, "start", path), path + ".start", 0, frames - 1);
    segment.end = read.integer(read.field(e, "end", path), path + ".end", segment.start + 1, frames);
    segment.behaviour =
        read.integer(read.field(e, "behaviour", path), path + ".behaviour", 0, long(library.behaviours.size()) - 1);
    segment.moments.count = read.number(read.field(e, "count", path), path + ".count", 1, 1e12);
    segment.moments.mean = read.vector(read.field(e, "mean", path), path + ".mean", -1e12);
    segment.moments.variance = read.vector(read.field(e, "variance", path), path + ".variance", 0);
    library.behaviours[std::size_t(segment.behaviour)].moments.add(segment.moments);
    library.segments.push_back(std::move(segment));
  }
  if (learnAgain) learnNaming(library);
  return library;
}

}  // namespace motionseg
