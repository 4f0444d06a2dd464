// The takes a command works on (take_files.h).
#include "take_files.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <sstream>

#include "manifest.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/labels.h"
#include "motionseg/io/motion_io.h"

namespace motionseg::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string lowerExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

namespace {

bool isMotionFile(const fs::path& path) {
  const std::string extension = lowerExtension(path);
  return extension == ".bvh" || extension == ".amc";
}

// The ASF an AMC is read with when nothing names one: the only ASF beside it, or the one whose
// name is the longest prefix of the AMC's; empty when there is none.
std::string asfBeside(const fs::path& amc) {
  std::vector<fs::path> candidates;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(amc.parent_path().empty() ? "." : amc.parent_path(), error))
    if (entry.is_regular_file() && lowerExtension(entry.path()) == ".asf") candidates.push_back(entry.path());
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() == 1) return candidates[0].string();
  const std::string stem = amc.stem().string();
  fs::path best;
  for (const fs::path& asf : candidates) {
    const std::string name = asf.stem().string();
    if (stem.rfind(name, 0) == 0 && name.size() > best.stem().string().size()) best = asf;
  }
  return best.string();
}

std::string relativeTo(const fs::path& base, const std::string& path) {
  if (path.empty()) return "";
  const fs::path p(path);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

void addPath(const std::string& path, std::vector<TakeFile>& items) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    std::vector<fs::path> found;
    for (auto it = fs::recursive_directory_iterator(path, error); !error && it != fs::recursive_directory_iterator();
         it.increment(error))
      if (it->is_regular_file() && isMotionFile(it->path())) found.push_back(it->path().lexically_normal());
    if (error) throw InputError(path, 0, "cannot read the folder: " + error.message());
    std::sort(found.begin(), found.end());
    for (const fs::path& file : found) items.push_back({file.string(), "", ""});
  } else {
    items.push_back({fs::path(path).lexically_normal().string(), "", ""});
  }
}

std::vector<TakeFile> readCsvManifest(const std::string& path) {
  const fs::path base = fs::path(path).parent_path();
  std::vector<TakeFile> items;
  int motionColumn = -1, asfColumn = -1, labelsColumn = -1, labelColumn = -1;
  int lineNumber = 0;
  std::string line;
  std::istringstream text(readFile(path));
  while (std::getline(text, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> fields = splitCsvLine(line, path, lineNumber);
    if (motionColumn < 0) {
      for (int c = 0; c < int(fields.size()); ++c) {
        if (fields[c] == "motion") motionColumn = c;
        if (fields[c] == "asf") asfColumn = c;
        if (fields[c] == "labels") labelsColumn = c;
        if (fields[c] == "label") labelColumn = c;
      }
      if (motionColumn < 0)
        throw InputError(path, lineNumber, "expected a header naming the columns motion[,asf][,labels][,label]");
      continue;
    }
    auto field = [&](int c) { return c >= 0 && c < int(fields.size()) ? fields[std::size_t(c)] : std::string(); };
    if (field(motionColumn).empty()) throw InputError(path, lineNumber, "expected a motion file in the row");
    items.push_back({relativeTo(base, field(motionColumn)), relativeTo(base, field(asfColumn)),
                     relativeTo(base, field(labelsColumn)), field(labelColumn)});
  }
  return items;
}

// The bench's manifest: its sequences that are files as they are (joins, the synthetic sample and
// a file played at another tempo are made by bench).
std::vector<TakeFile> readJsonManifest(const std::string& path, const Args& args) {
  const nlohmann::json manifest = readManifestJson(path);
  const fs::path data = manifestDataFolder(args, path, manifest);
  std::vector<TakeFile> items;
  for (const nlohmann::json& entry : manifest["sequences"])
    if (entry.is_object() && entry.contains("motion") && entry["motion"].is_string() && !entry.contains("tempo"))
      items.push_back({relativeTo(data, entry["motion"]), relativeTo(data, entry.value("asf", std::string())),
                       relativeTo(data, entry.value("labels", std::string()))});
  return items;
}

}  // namespace

std::vector<TakeFile> collectTakeFiles(const Args& args, const char* command) {
  std::vector<TakeFile> items;
  for (const std::string& path : args.positional) addPath(path, items);
  if (args.has("list")) {
    const std::string list = args.get("list");
    std::istringstream text(readFile(list));
    std::string line;
    while (std::getline(text, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
      addPath(relativeTo(fs::path(list).parent_path(), line), items);
    }
  }
  if (args.has("manifest")) {
    const std::string manifest = args.get("manifest");
    const std::vector<TakeFile> listed =
        lowerExtension(manifest) == ".json" ? readJsonManifest(manifest, args) : readCsvManifest(manifest);
    items.insert(items.end(), listed.begin(), listed.end());
  }
  if (items.empty())
    throw InputError("arguments", 0,
                     std::string(command) + " expects files or folders, --list FILE or --manifest FILE");
  std::stable_sort(items.begin(), items.end(),
                   [](const TakeFile& a, const TakeFile& b) { return a.motion < b.motion; });
  items.erase(std::unique(items.begin(), items.end(),
                          [](const TakeFile& a, const TakeFile& b) { return a.motion == b.motion; }),
              items.end());
  // The ASF and labels the manifest left open, by the rules above.
  const std::string pattern = args.get("labels-pattern");
  for (TakeFile& item : items) {
    const fs::path motion(item.motion);
    if (item.asf.empty() && lowerExtension(motion) == ".amc")
      item.asf = args.has("asf") ? args.get("asf") : asfBeside(motion);
    if (item.labels.empty() && !pattern.empty()) {
      const std::string labels = labelsByPattern(pattern, item.motion);
      std::error_code error;
      if (fs::is_regular_file(labels, error)) item.labels = labels;
    }
  }
  return items;
}

std::string labelsByPattern(const std::string& pattern, const std::string& motion) {
  const fs::path path(motion);
  std::string name = pattern;
  for (std::size_t at; (at = name.find("{stem}")) != std::string::npos;) name.replace(at, 6, path.stem().string());
  return relativeTo(path.parent_path(), name);
}

Motion loadTakeFile(const TakeFile& take) {
  if (lowerExtension(take.motion) == ".amc" && take.asf.empty())
    throw InputError(take.motion, 0, "no ASF found beside it: pass --asf or name one in a manifest");
  return loadMotionFiles(take.motion, take.asf);
}

}  // namespace motionseg::cli
