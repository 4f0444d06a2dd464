// The bench's manifest (bench/manifest.json), read by `bench` and by `batch`: its JSON, checked
// to hold a "sequences" array, and the data folder its paths are under.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "args.h"

namespace motionseg::cli {

// Throws InputError(path, 0, ...) when it is not JSON or has no "sequences" array.
nlohmann::json readManifestJson(const std::string& path);

// --data, else $MOTIONSEG_DATA, else the manifest's "data" relative to it (../../shared/data
// when it names none).
std::filesystem::path manifestDataFolder(const Args& args, const std::string& path, const nlohmann::json& manifest);

}  // namespace motionseg::cli
