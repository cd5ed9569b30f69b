// The layers and core's areas as the build declares them, checked against every #include of the
// sources. The include root is the project root, so a file can name any header whatever its
// target links: only this scan sees an include that goes against the declared order.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = PLASTICFIT_SOURCE_DIR;

struct Include {
  fs::path file;  // relative to the project root
  int line = 0;
  std::string header;  // as written between the quotes or brackets
};

std::string where(const Include& include) {
  return include.file.string() + ":" + std::to_string(include.line) + ": #include " +
         include.header;
}

// Every #include of the C++ sources under `folder` (relative to the project root).
std::vector<Include> includes_under(const std::string& folder) {
  static const std::regex directive(R"(^\s*#\s*include\s*([<"][^>"]+[>"]))");
  std::vector<Include> found;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    std::ifstream in(entry.path());
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
      std::smatch m;
      if (std::regex_search(text, m, directive))
        found.push_back({fs::relative(entry.path(), kRoot), line, m[1].str()});
    }
  }
  return found;
}

std::string quoted_path(const Include& include) {
  return include.header.front() == '"' ? include.header.substr(1, include.header.size() - 2) : "";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The areas of core and the areas each depends on, as core/CMakeLists.txt declares them.
std::map<std::string, std::set<std::string>> declared_areas() {
  std::ifstream in(PLASTICFIT_CORE_AREAS);
  std::map<std::string, std::set<std::string>> areas;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    std::istringstream deps(line.substr(colon + 1));
    std::set<std::string>& d = areas[line.substr(0, colon)];
    for (std::string dep; deps >> dep;) d.insert(dep);
  }
  return areas;
}

TEST(IncludeOrder, CoresAreasAreDeclaredAsADagOverAreasThatExist) {
  const auto areas = declared_areas();
  ASSERT_GE(areas.size(), 2u) << "no areas read from " << PLASTICFIT_CORE_AREAS;
  for (const auto& [area, deps] : areas)
    for (const std::string& dep : deps) EXPECT_TRUE(areas.count(dep)) << area << " -> " << dep;
  // Kahn's algorithm: every area can be placed after all it depends on.
  std::set<std::string> placed;
  bool progress = true;
  while (progress) {
    progress = false;
    for (const auto& [area, deps] : areas)
      if (!placed.count(area) && std::all_of(deps.begin(), deps.end(), [&](const std::string& d) {
            return placed.count(d) > 0;
          })) {
        placed.insert(area);
        progress = true;
      }
  }
  for (const auto& [area, deps] : areas)
    EXPECT_TRUE(placed.count(area)) << "core/" << area << " is on a dependency cycle";
}

TEST(IncludeOrder, EveryCoreFileLivesInADeclaredArea) {
  const auto areas = declared_areas();
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kRoot / "core")) {
    if (!entry.is_regular_file() || entry.path().filename() == "CMakeLists.txt") continue;
    const fs::path relative = fs::relative(entry.path(), kRoot / "core");
    EXPECT_TRUE(std::distance(relative.begin(), relative.end()) == 2 &&
                areas.count(relative.begin()->string()))
        << "core/" << relative.string() << " is not in a declared area folder";
  }
}

TEST(IncludeOrder, CoreAreasIncludeOnlyThemselvesAndWhatTheyDependOn) {
  const auto areas = declared_areas();
  static const std::regex core_header(R"(core/([a-z_]+)/[a-z_0-9]+\.h)");
  for (const Include& include : includes_under("core")) {
    const std::string area =
        include.file.begin()->string() == "core" ? std::next(include.file.begin())->string() : "";
    const std::string path = quoted_path(include);
    if (path.empty()) continue;
    std::smatch m;
    ASSERT_TRUE(std::regex_match(path, m, core_header))
        << where(include) << ": core includes only core/<area>/ headers";
    const std::string target = m[1].str();
    EXPECT_TRUE(target == area || (areas.count(area) && areas.at(area).count(target)))
        << where(include) << ": core/" << area << " does not depend on core/" << target
        << " (core/CMakeLists.txt)";
    EXPECT_TRUE(fs::exists(kRoot / path)) << where(include) << ": no such header";
  }
}

// app -> viewers -> core and app -> io -> core; core knows no toolkit, io no Qt.
TEST(IncludeOrder, LayersPointOneWay) {
  const std::map<std::string, std::vector<std::string>> forbidden = {
      {"core", {"\"io/", "\"app/", "\"viewers/", "\"tests/", "<Q", "<vtk", "<itk", "<gdcm"}},
      {"io", {"\"app/", "\"viewers/", "\"tests/", "<Q"}},
      {"viewers", {"\"app/", "\"io/", "\"tests/"}},
      {"app", {"\"tests/"}},
  };
  for (const auto& [layer, prefixes] : forbidden)
    for (const Include& include : includes_under(layer))
      for (const std::string& prefix : prefixes)
        EXPECT_FALSE(starts_with(include.header, prefix))
            << where(include) << ": " << layer << " must not include " << prefix.substr(1) << "...";
}

}  // namespace
