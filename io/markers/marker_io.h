#pragma once
// Marker files: 3D Slicer markups (.mrk.json, read and write), Slicer .fcsv (import) and CSV.
// Everything in and out of pf::MarkerSet is LPS millimetres; RAS files are converted here.
#include "core/types/markers.h"

#include <string>
#include <vector>

namespace pf {

// .mrk.json: one markup per list. PlasticFit's kind is in a `plasticfit` object per markup:
// "landmark-template" / "landmark-scan" (pairs matched by order, equal labels), "icp",
// "attachment-template" / "attachment-target". A Slicer file without `plasticfit` objects is
// read as ICP markers (all its point lists together).
// Reading throws FileError for lists of different lengths, two lists of one pair kind, an
// unknown kind, a kind on a markup that is not a point list, or points without a position in a
// pair list. It only warns for what loses nothing PlasticFit uses: pair labels that differ
// (Slicer names each list's points after the list; the template's label is kept), markups that
// are not "Fiducial" point lists (skipped), and unplaced ICP points (skipped).
MarkerSet read_markups_json(const std::string& path, std::vector<std::string>& warnings);
// As above, printing the warnings to std::cerr as "<path>: warning: ...".
MarkerSet read_markups_json(const std::string& path);
// Writes LPS mm with every number exact; refuses non-finite positions (FileError).
void write_markups_json(const std::string& path, const MarkerSet& markers);

// .fcsv of any Slicer version (coordinate system from the header; RAS when not stated).
// Keeps labels and lock flags (Slicer 3's list-wide "# locked = 1" locks every point).
std::vector<MarkerPoint> read_fcsv(const std::string& path);

// CSV with a header row: x,y,z[,label][,locked], columns in any order, names in any case;
// an unknown column is an error. Written with every number exact (shortest round-trip text).
std::vector<MarkerPoint> read_point_csv(const std::string& path);
void write_point_csv(const std::string& path, const std::vector<MarkerPoint>& points);

// CSV with a header row:
// template_x,template_y,template_z,target_x,target_y,target_z[,label][,locked].
std::vector<MarkerPair> read_pair_csv(const std::string& path);
void write_pair_csv(const std::string& path, const std::vector<MarkerPair>& pairs);

}  // namespace pf
