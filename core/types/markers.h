#pragma once
// The clinician's marks: landmark pairs, ICP markers and attachments, in LPS mm.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace pf {

// A point with no correspondence (an ICP marker on the organ boundary in the scan).
struct MarkerPoint {
  std::string label;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool locked = false;
};

// A correspondence: a material point of the template and where it must go (a landmark's
// position in the scan, or an attachment's position on the bone).
struct MarkerPair {
  std::string label;
  Eigen::Vector3d template_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  bool locked = false;
};

struct MarkerSet {
  std::vector<MarkerPair> landmarks;
  std::vector<MarkerPoint> icp;
  std::vector<MarkerPair> attachments;

  bool empty() const { return landmarks.empty() && icp.empty() && attachments.empty(); }
};

}  // namespace pf
