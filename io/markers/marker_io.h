#pragma once
// Marker files: 3D Slicer markups (.mrk.json, read and write), Slicer .fcsv (import) and CSV.
// Everything in and out of pf::MarkerSet is LPS millimetres; RAS files are converted here.
#include "core/markers.h"

#include <string>
#include <vector>

namespace pf {

// .mrk.json: one markup per list. PlasticFit's kind is in a `plasticfit` object per markup:
// "landmark-template" / "landmark-scan" (pairs matched by order, equal labels), "icp",
// "attachment-template" / "attachment-target". A Slicer file without `plasticfit` objects is
// read as ICP markers.
MarkerSet read_markups_json(const std::string& path);
void write_markups_json(const std::string& path, const MarkerSet& markers);

// .fcsv of any Slicer version (coordinate system from the header; RAS when not stated).
std::vector<MarkerPoint> read_fcsv(const std::string& path);

// CSV with a header row: x,y,z[,label].
std::vector<MarkerPoint> read_point_csv(const std::string& path);
void write_point_csv(const std::string& path, const std::vector<MarkerPoint>& points);

// CSV with a header row: template_x,template_y,template_z,target_x,target_y,target_z[,label].
std::vector<MarkerPair> read_pair_csv(const std::string& path);
void write_pair_csv(const std::string& path, const std::vector<MarkerPair>& pairs);

}  // namespace pf
