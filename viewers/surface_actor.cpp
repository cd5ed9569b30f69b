#include "viewers/surface_actor.h"

#include <QColor>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace pf {

vtkSmartPointer<vtkLookupTable> coloring_lookup_table(const MeshColoring& coloring) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetHueRange(0.667, 0.0);
  table->SetNumberOfTableValues(256);
  table->SetTableRange(coloring.minimum, coloring.maximum);
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  table->Build();
  return table;
}

vtkSmartPointer<vtkActor> surface_actor(vtkPolyData* surface, const QColor& color,
                                        const MeshColoring& coloring) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (coloring.empty()) {
    mapper->SetInputData(surface);
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
    actor->GetProperty()->SetOpacity(0.6);
    return actor;
  }
  // A shallow copy shares the points (live updates) but carries its own scalars.
  auto painted = vtkSmartPointer<vtkPolyData>::New();
  painted->ShallowCopy(surface);
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("coloring");
  values->SetNumberOfValues(coloring.values.size());
  for (Eigen::Index i = 0; i < coloring.values.size(); ++i) values->SetValue(i, coloring.values[i]);
  if (coloring.per_triangle) {
    painted->GetCellData()->SetScalars(values);
    mapper->SetScalarModeToUseCellData();
  } else {
    painted->GetPointData()->SetScalars(values);
    mapper->SetScalarModeToUsePointData();
  }
  mapper->SetInputData(painted);
  mapper->ScalarVisibilityOn();
  mapper->SetLookupTable(coloring_lookup_table(coloring));
  mapper->UseLookupTableScalarRangeOn();
  return actor;
}

}  // namespace pf
