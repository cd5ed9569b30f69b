#include "app/gui/marking/marker_list_dock.h"

#include "app/gui/marking/marker_table_model.h"
#include "app/gui/marking/marking_tools.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace pf {

MarkerListDock::MarkerListDock(MarkerDocument* document, MarkingTools* tools, QWidget* parent)
    : QDockWidget("Markers", parent), document_(document), tools_(tools) {
  setObjectName("markers_dock");
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* organ_row = new QHBoxLayout;
  organ_row->addWidget(new QLabel("Organ:"));
  organ_box_ = new QComboBox;
  organ_box_->setObjectName("organ_box");
  organ_row->addWidget(organ_box_, 1);
  layout->addLayout(organ_row);

  tabs_ = new QTabWidget;
  const char* titles[] = {"Landmarks", "ICP", "Attachments"};
  for (MarkerKind kind : all_marker_kinds) {
    const int k = static_cast<int>(kind);
    models_[k] = new MarkerTableModel(document, kind, this);
    proxies_[k] = new QSortFilterProxyModel(this);
    proxies_[k]->setSourceModel(models_[k]);
    proxies_[k]->setSortRole(MarkerTableModel::sort_role);
    auto* table = new QTableView;
    tables_[k] = table;
    table->setObjectName(QString("%1_table").arg(QString(titles[k]).toLower()));
    table->setModel(proxies_[k]);
    table->setSortingEnabled(true);
    table->sortByColumn(-1, Qt::AscendingOrder);  // file order until the user sorts
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    if (kind != MarkerKind::attachment) table->hideColumn(MarkerTableModel::BoneVertex);
    if (kind == MarkerKind::icp) table->hideColumn(MarkerTableModel::TemplatePoint);
    tabs_->addTab(table, titles[k]);
    connect(table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this, kind] { tableSelectionChanged(kind); });
    connect(proxies_[k], &QAbstractItemModel::modelReset, this, &MarkerListDock::showSelection);
    connect(proxies_[k], &QAbstractItemModel::modelReset, this, [this, k, titles] {
      tabs_->setTabText(k, QString("%1 (%2)").arg(titles[k]).arg(models_[k]->rowCount()));
    });
    connect(table, &QTableView::doubleClicked, this, [this, k](const QModelIndex& index) {
      if (index.column() != MarkerTableModel::Label && index.column() != MarkerTableModel::Locked)
        emit jumpRequested(models_[k]->idAt(proxies_[k]->mapToSource(index).row()));
    });
  }
  layout->addWidget(tabs_, 1);

  auto* buttons = new QHBoxLayout;
  auto* jump = new QPushButton("&Jump to");
  jump->setToolTip("Centre the slice views on the selected marker (or double-click a row)");
  auto* remove = new QPushButton("&Delete");
  remove->setToolTip("Delete the selected markers (Del); Ctrl+Z brings them back");
  buttons->addWidget(jump);
  buttons->addWidget(remove);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(jump, &QPushButton::clicked, this, &MarkerListDock::jumpToSelected);
  connect(remove, &QPushButton::clicked, this, &MarkerListDock::deleteSelected);
  setWidget(content);

  connect(document, &MarkerDocument::organsChanged, this, &MarkerListDock::fillOrgans);
  connect(document, &MarkerDocument::selectionChanged, this, &MarkerListDock::showSelection);
  connect(organ_box_, qOverload<int>(&QComboBox::activated), tools, &MarkingTools::setActiveOrgan);
  connect(tools, &MarkingTools::activeOrganChanged, this, [this](int organ) {
    organ_box_->setCurrentIndex(organ);
    for (MarkerTableModel* model : models_) model->setOrgan(organ);
  });
  connect(tools, &MarkingTools::toolChanged, this, [this](MarkingTool tool) {
    if (tool == MarkingTool::Landmark) tabs_->setCurrentIndex(0);
    if (tool == MarkingTool::Icp) tabs_->setCurrentIndex(1);
    if (tool == MarkingTool::Attachment) tabs_->setCurrentIndex(2);
  });
  fillOrgans();
}

QTableView* MarkerListDock::table(MarkerKind kind) const { return tables_[static_cast<int>(kind)]; }

MarkerTableModel* MarkerListDock::model(MarkerKind kind) const {
  return models_[static_cast<int>(kind)];
}

void MarkerListDock::fillOrgans() {
  const QSignalBlocker blocker(organ_box_);
  organ_box_->clear();
  for (int o = 0; o < document_->organCount(); ++o) organ_box_->addItem(document_->organName(o));
  organ_box_->setCurrentIndex(tools_->activeOrgan());
}

void MarkerListDock::tableSelectionChanged(MarkerKind kind) {
  if (syncing_) return;
  const int k = static_cast<int>(kind);
  std::vector<MarkerId> ids;
  for (const QModelIndex& row : tables_[k]->selectionModel()->selectedRows())
    ids.push_back(models_[k]->idAt(proxies_[k]->mapToSource(row).row()));
  document_->setSelection(ids);
}

void MarkerListDock::showSelection() {
  syncing_ = true;
  bool tab_chosen = false;
  for (MarkerKind kind : all_marker_kinds) {
    const int k = static_cast<int>(kind);
    QItemSelection rows;
    for (MarkerId id : document_->selection()) {
      const int row = models_[k]->rowOf(id);
      if (row < 0) continue;
      const QModelIndex index = proxies_[k]->mapFromSource(models_[k]->index(row, 0));
      rows.select(index, index);
      if (!tab_chosen) {
        tabs_->setCurrentIndex(k);
        tables_[k]->scrollTo(index);
        tab_chosen = true;
      }
    }
    tables_[k]->selectionModel()->select(
        rows, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  }
  syncing_ = false;
}

void MarkerListDock::deleteSelected() { document_->removeMarkers(document_->selection()); }

void MarkerListDock::jumpToSelected() {
  if (!document_->selection().empty()) emit jumpRequested(document_->selection().front());
}

}  // namespace pf
