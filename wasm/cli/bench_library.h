// `motionseg bench`'s behaviour library scenarios (bench/README.md): the manifest's "library"
// entries, each a row of results (an "error" instead when it could not run), and their table.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace motionseg::cli {

// only: run only the scenario of that name (empty: all).
nlohmann::json benchLibrary(const nlohmann::json& manifest, const std::filesystem::path& data,
                            const std::string& manifestPath, const std::string& only);
std::string libraryMarkdown(const nlohmann::json& rows);

}  // namespace motionseg::cli
