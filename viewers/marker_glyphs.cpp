#include "viewers/marker_glyphs.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <array>

namespace pf {
namespace {

// One actor: points (drawn as spheres of `size` pixels) or lines, coloured per point.
struct GlyphLayer {
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();

  GlyphLayer(bool points, double size) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    if (points) {
      property->SetPointSize(size);
      property->SetRenderPointsAsSpheres(true);
    } else {
      property->SetLineWidth(size);
      property->LightingOff();
    }
    actor->PickableOff();
  }

  void set(const std::vector<std::pair<Eigen::Vector3d, QColor>>& vertices, bool lines) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetNumberOfComponents(3);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const vtkIdType id = points->InsertNextPoint(vertices[i].first.data());
      const QColor& c = vertices[i].second;
      const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()),
                                    static_cast<unsigned char>(c.green()),
                                    static_cast<unsigned char>(c.blue())};
      colors->InsertNextTypedTuple(rgb);
      if (!lines) {
        cells->InsertNextCell(1, &id);
      } else if (i % 2 == 1) {
        const vtkIdType segment[2] = {id - 1, id};
        cells->InsertNextCell(2, segment);
      }
    }
    data->Initialize();
    data->SetPoints(points);
    data->GetPointData()->SetScalars(colors);
    if (lines)
      data->SetLines(cells);
    else
      data->SetVerts(cells);
    data->Modified();
    actor->SetVisibility(!vertices.empty());
  }
};

}  // namespace

struct MarkerGlyphs::Impl {
  // Owned too: the view may be destroyed first.
  vtkSmartPointer<vtkRenderer> renderer;
  GlyphLayer links{false, 2.0};
  GlyphLayer dots{true, 10.0};
  GlyphLayer highlighted{true, 16.0};
};

MarkerGlyphs::MarkerGlyphs(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  impl_->renderer = renderer;
  for (GlyphLayer* layer : {&impl_->links, &impl_->dots, &impl_->highlighted}) {
    layer->actor->SetVisibility(false);
    renderer->AddActor(layer->actor);
  }
}

MarkerGlyphs::~MarkerGlyphs() {
  for (GlyphLayer* layer : {&impl_->links, &impl_->dots, &impl_->highlighted})
    impl_->renderer->RemoveActor(layer->actor);
}

void MarkerGlyphs::show(const std::vector<MarkerDot>& dots, const std::vector<MarkerLink>& links) {
  std::vector<std::pair<Eigen::Vector3d, QColor>> plain, highlighted, segments;
  for (const MarkerDot& dot : dots)
    (dot.highlighted ? highlighted : plain).emplace_back(dot.position, dot.color);
  for (const MarkerLink& link : links) {
    segments.emplace_back(link.from, link.color);
    segments.emplace_back(link.to, link.color);
  }
  impl_->dots.set(plain, false);
  impl_->highlighted.set(highlighted, false);
  impl_->links.set(segments, true);
}

}  // namespace pf
