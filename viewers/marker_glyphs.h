#pragma once
// Markers drawn in one view: round dots of a fixed size on screen (larger when highlighted)
// and line segments (a landmark's template point to its scan point), in LPS mm. The caller
// decides what is shown where; this only draws it.
#include <Eigen/Core>
#include <QColor>

#include <memory>
#include <vector>

class vtkRenderer;

namespace pf {

struct MarkerDot {
  Eigen::Vector3d position;
  QColor color;
  bool highlighted = false;  // selected or the worst error: drawn larger
};

struct MarkerLink {
  Eigen::Vector3d from;
  Eigen::Vector3d to;
  QColor color;
};

class MarkerGlyphs {
 public:
  // Adds its actors to `renderer` and removes them on destruction.
  explicit MarkerGlyphs(vtkRenderer* renderer);
  ~MarkerGlyphs();
  MarkerGlyphs(const MarkerGlyphs&) = delete;
  MarkerGlyphs& operator=(const MarkerGlyphs&) = delete;

  void show(const std::vector<MarkerDot>& dots, const std::vector<MarkerLink>& links);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
