#pragma once
// The marker list: the active organ (a combo box) and one sortable table per kind (landmark
// pairs, ICP markers, attachments). Selecting rows selects the markers (highlighted in the
// views, and the other way round); a label cell is edited in place; the Locked box locks;
// Delete removes the selected markers; double click or "Jump to" centres the views on one.
#include "app/gui/marking/marker_document.h"

#include <QDockWidget>

#include <array>

class QComboBox;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;

namespace pf {

class MarkerTableModel;
class MarkingTools;

class MarkerListDock : public QDockWidget {
  Q_OBJECT

 public:
  MarkerListDock(MarkerDocument* document, MarkingTools* tools, QWidget* parent = nullptr);

  QTableView* table(MarkerKind kind) const;
  MarkerTableModel* model(MarkerKind kind) const;
  QComboBox* organBox() const { return organ_box_; }
  void deleteSelected();
  void jumpToSelected();

 signals:
  void jumpRequested(MarkerId id);

 private:
  void fillOrgans();
  void showSelection();
  void tableSelectionChanged(MarkerKind kind);

  MarkerDocument* document_;
  MarkingTools* tools_;
  QComboBox* organ_box_;
  QTabWidget* tabs_;
  std::array<QTableView*, 3> tables_{};
  std::array<MarkerTableModel*, 3> models_{};
  std::array<QSortFilterProxyModel*, 3> proxies_{};
  bool syncing_ = false;
};

}  // namespace pf
