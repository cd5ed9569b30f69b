#pragma once
// The marker files the app reads and writes, all through io/markers, so that the app opens
// what the CLI's `fit` reads and the reverse. Qt-free.
#include "core/types/markers.h"

#include <string>
#include <vector>

namespace pf {

// The names `plasticfit-cli fit CASE_FOLDER` reads (see io/fit_case/fit_case.h).
inline constexpr const char* case_landmarks_csv = "landmarks.csv";
inline constexpr const char* case_icp_csv = "icp.csv";
inline constexpr const char* case_attachments_csv = "attachments.csv";

// A markers file by its name: .mrk.json (every kind), .fcsv (ICP markers), .csv: a pair CSV
// (template_x,...,target_z) holds landmarks, or attachments when its name starts with
// "attachment"; a point CSV (x,y,z) holds ICP markers. Throws pf::FileError naming the file.
MarkerSet read_marker_file(const std::string& path, std::vector<std::string>& warnings);

// landmarks.csv, icp.csv and attachments.csv in `folder` (each written atomically; a kind
// without markers gets a file with the header only, so no stale file of an earlier export
// is left to be read with the new ones).
void write_case_marker_csvs(const std::string& folder, const MarkerSet& markers);

}  // namespace pf
