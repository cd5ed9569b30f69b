#pragma once
// pf::FitSettings as a JSON object whose keys are the fields' names (snake_case). Internal to
// pf_io_case: nlohmann/json stays out of the public headers.
#include "core/fit/plastic_fit.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pf {

// Overrides the fields named in `object` and keeps the others. Throws pf::FileError naming
// `file` for an unknown key (and the known ones), a value of the wrong type or a non-object.
void read_fit_settings(const nlohmann::ordered_json& object, const std::string& file,
                       FitSettings& settings);

nlohmann::ordered_json fit_settings_json(const FitSettings& settings);

}  // namespace pf
