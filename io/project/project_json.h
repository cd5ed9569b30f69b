#pragma once
// The project file's JSON, without the files it names: shared by the project reader/writer and
// the journal (whose "set_project" records hold a whole project). Internal to pf_io_project:
// nlohmann/json stays out of the public headers.
#include "io/project/project.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace pf {

// The project file's object, paths relative to `dir` where they can be (see project.h).
nlohmann::ordered_json project_json(const Project& project, const std::filesystem::path& dir);

// The project in `root`, paths resolved against `dir`, markers left empty. Checks keys and
// types only, not whether the named files exist. Throws pf::FileError naming `file`.
Project project_from_json(const nlohmann::ordered_json& root, const std::filesystem::path& dir,
                          const std::string& file);

// An organ's attachment bone vertices as the file holds them: runs of consecutive attachments
// on one bone, [{"bone": "humerus", "vertices": [812, 813]}, ...] (-1: a vertex not known).
nlohmann::ordered_json bone_vertices_json(const std::vector<BoneVertex>& vertices);
// Throws pf::FileError naming `file` and `where` for anything else.
std::vector<BoneVertex> bone_vertices_from_json(const nlohmann::ordered_json& runs,
                                                const std::string& where, const std::string& file);

// `path` relative to `dir` unless they share nothing but the root; absolute in, as written out.
std::string portable_path(const std::string& path, const std::filesystem::path& dir);

// `written` (relative or absolute) as an absolute, normalised path.
std::string resolved_path(const std::string& written, const std::filesystem::path& dir);

}  // namespace pf
