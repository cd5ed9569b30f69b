#pragma once
// What all views of one scan show: the volume, the template meshes and the linked cursor (an
// LPS point in mm that every slice passes through), plus the display window/level.
// Views observe it through signals. VTK types are only forward-declared here.
#include "core/types/mesh.h"
#include "core/types/volume.h"
#include "viewers/mesh_coloring.h"
#include "viewers/window_level.h"

#include <QColor>
#include <QObject>
#include <QString>

#include <Eigen/Core>

#include <memory>

class vtkImageData;
class vtkPolyData;

namespace pf {

// A template or bone the user marks on, or a fit's review overlay (its template and result shown
// beside the organ), which the marking tools leave alone.
enum class MeshRole { markable, review };

class ViewerScene : public QObject {
  Q_OBJECT

 public:
  explicit ViewerScene(QObject* parent = nullptr);
  ~ViewerScene() override;

  // Replaces the scan; the cursor moves to the volume's centre and the window/level to "auto".
  void setVolume(std::shared_ptr<const Volume> volume);
  const Volume* volume() const;
  std::shared_ptr<const Volume> sharedVolume() const;
  // The scan as VTK image in voxel-index space (origin 0, spacing 1): reslice it through
  // inverse(voxel_to_lps), never through vtkImageData's own geometry.
  vtkImageData* voxelImage() const;

  // Adds a template mesh (LPS mm) with the next colour of a fixed palette; returns its index.
  int addMesh(const Mesh& mesh, const QString& name, MeshRole role = MeshRole::markable);
  int meshCount() const;
  QString meshName(int index) const;
  MeshRole meshRole(int index) const;
  QColor meshColor(int index) const;
  vtkPolyData* meshSurface(int index) const;  // triangles, LPS mm
  void removeAllMeshes();
  // Removes one mesh; the later ones move down one index.
  void removeMesh(int index);

  // A fit's live result: new positions for the same vertices (LPS mm).
  void setMeshVertices(int index, const Vertices& vertices);
  // Shown in every view or hidden (contours and 3D surface alike).
  void setMeshVisible(int index, bool visible);
  bool meshVisible(int index) const;
  void setMeshColor(int index, const QColor& color);
  // A scalar field painted on the mesh in the 3D view, with a colour bar; empty: solid colour.
  void setMeshColoring(int index, MeshColoring coloring);
  const MeshColoring& meshColoring(int index) const;

  Eigen::Vector3d cursor() const;
  // Moves the linked cursor; clamped into the volume when there is one.
  void setCursor(const Eigen::Vector3d& lps);

  WindowLevel windowLevel() const;
  void setWindowLevel(const WindowLevel& wl);

  // The intensity at an LPS point (trilinear), or false outside the volume.
  bool intensityAt(const Eigen::Vector3d& lps, float* value) const;

 signals:
  void volumeChanged();
  void meshesChanged();
  void meshGeometryChanged(int index);  // positions only
  void meshStyleChanged(int index);     // visibility, colour or coloring
  void cursorChanged(const Eigen::Vector3d& lps);
  void windowLevelChanged();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Distinct colours for meshes, chosen to stand out on grey-scale images.
QColor mesh_palette_color(int index);

}  // namespace pf
