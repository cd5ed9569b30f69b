#pragma once
// A ProjectEdit as one JSON object (a journal line). Internal to pf_io_project.
#include "io/project/project_edit.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace pf {

// Paths in a SetProject are written relative to `dir` (the journal's folder) where they can be.
nlohmann::ordered_json edit_json(const ProjectEdit& edit, const std::filesystem::path& dir);

// Throws std::invalid_argument (or nlohmann::json::exception) for an object that is not an edit.
ProjectEdit edit_from_json(const nlohmann::ordered_json& object, const std::filesystem::path& dir);

}  // namespace pf
