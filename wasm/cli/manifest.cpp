#include "manifest.h"

#include <cstdlib>

#include "motionseg/error.h"
#include "motionseg/io/motion_io.h"

namespace motionseg::cli {

nlohmann::json readManifestJson(const std::string& path) {
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(path, 0, std::string("expected JSON: ") + error.what());
  }
  if (!manifest.is_object() || !manifest.contains("sequences") || !manifest["sequences"].is_array())
    throw InputError(path, 0, "expected an object with a \"sequences\" array");
  return manifest;
}

std::filesystem::path manifestDataFolder(const Args& args, const std::string& path, const nlohmann::json& manifest) {
  std::filesystem::path data;
  if (args.has("data"))
    data = args.get("data");
  else if (const char* env = std::getenv("MOTIONSEG_DATA"))
    data = env;
  else
    data = std::filesystem::absolute(std::filesystem::path(path)).parent_path() /
           manifest.value("data", std::string("../../shared/data"));
  return data.lexically_normal();
}

}  // namespace motionseg::cli
