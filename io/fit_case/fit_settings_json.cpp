#include "io/fit_case/fit_settings_json.h"

#include "io/file_error.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace pf {

namespace {

// The one list of settings and their names, for reading and writing alike.
template <class Settings, class Visit>
void for_each_setting(Settings& s, Visit&& visit) {
  visit("alpha", s.alpha);
  visit("beta", s.beta);
  visit("attachment_stiffness", s.attachment_stiffness);
  visit("youngs_modulus", s.youngs_modulus);
  visit("poisson_ratio", s.poisson_ratio);
  visit("landmark_stage", s.landmark_stage);
  visit("keep_landmarks_in_icp_stage", s.keep_landmarks_in_icp_stage);
  visit("landmark_weight_in_icp_stage", s.landmark_weight_in_icp_stage);
  visit("max_iterations_per_stage", s.max_iterations_per_stage);
  visit("icp_max_error_stop", s.icp_max_error_stop);
  visit("eta_stop", s.eta_stop);
  visit("stage_relative_decrease_stop", s.stage_relative_decrease_stop);
  visit("stall_iterations", s.stall_iterations);
  visit("stall_relative_decrease", s.stall_relative_decrease);
  visit("fp_eigenvalue_floor", s.fp_eigenvalue_floor);
}

template <class T>
void read_setting(const nlohmann::ordered_json& value, const std::string& key,
                  const std::string& file, T& field) {
  const auto wrong = [&](const char* expected) {
    return FileError(file, "setting '" + key + "' must be " + expected + ", not " + value.dump());
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (!value.is_boolean()) throw wrong("true or false");
    field = value.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    // get<T> would wrap a number outside T's range (1e19 iterations became negative).
    const bool in_range = value.is_number_unsigned()
                              ? value.get<std::uint64_t>() <=
                                    static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                              : value.is_number_integer() &&
                                    value.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
                                    value.get<std::int64_t>() <= std::numeric_limits<T>::max();
    if (!in_range) throw wrong("a whole number in the range of an int");
    field = value.get<T>();
  } else {
    if (!value.is_number() || !std::isfinite(value.get<double>())) throw wrong("a number");
    field = value.get<T>();
  }
}

}  // namespace

void read_fit_settings(const nlohmann::ordered_json& object, const std::string& file,
                       FitSettings& settings) {
  if (!object.is_object()) {
    throw FileError(file, "settings must be a JSON object, not " + object.dump());
  }
  for (const auto& item : object.items()) {
    // Not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const std::string& key = item.key();
    const nlohmann::ordered_json& value = item.value();
    bool known = false;
    for_each_setting(settings, [&](const char* name, auto& field) {
      if (key != name) return;
      read_setting(value, key, file, field);
      known = true;
    });
    if (!known) {
      std::string names;
      for_each_setting(settings, [&](const char* name, const auto&) {
        names += (names.empty() ? "" : ", ") + std::string(name);
      });
      throw FileError(file, "unknown setting '" + key + "' (settings: " + names + ")");
    }
  }
}

nlohmann::ordered_json fit_settings_json(const FitSettings& settings) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for_each_setting(settings, [&](const char* name, const auto& field) { object[name] = field; });
  return object;
}

}  // namespace pf
