#include "app/gui/marking/marker_table_model.h"

#include <QBrush>
#include <QColor>

namespace pf {
namespace {

QString point_text(const Eigen::Vector3d& p) {
  if (!p.allFinite()) return QStringLiteral("(not placed)");
  return QString("%1, %2, %3").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1);
}

}  // namespace

MarkerTableModel::MarkerTableModel(MarkerDocument* document, MarkerKind kind, QObject* parent)
    : QAbstractTableModel(parent), document_(document), kind_(kind) {
  // Simple and safe: the tables are small, a reset per change is cheap.
  const auto reset = [this](int organ) {
    if (organ != organ_) return;
    beginResetModel();
    endResetModel();
  };
  connect(document, &MarkerDocument::markersChanged, this, reset);
  connect(document, &MarkerDocument::errorsChanged, this, [this](int organ) {
    if (organ == organ_ && rowCount() > 0)
      emit dataChanged(index(0, Error), index(rowCount() - 1, Error));
  });
}

void MarkerTableModel::setOrgan(int organ) {
  beginResetModel();
  organ_ = organ;
  endResetModel();
}

const std::vector<MarkerRecord>* MarkerTableModel::markers() const {
  if (organ_ < 0 || organ_ >= document_->organCount()) return nullptr;
  return &document_->markers(organ_, kind_);
}

MarkerId MarkerTableModel::idAt(int row) const {
  const auto* list = markers();
  return list && row >= 0 && row < static_cast<int>(list->size()) ? (*list)[row].id : 0;
}

int MarkerTableModel::rowOf(MarkerId id) const {
  const auto* list = markers();
  if (!list) return -1;
  for (std::size_t r = 0; r < list->size(); ++r)
    if ((*list)[r].id == id) return static_cast<int>(r);
  return -1;
}

int MarkerTableModel::rowCount(const QModelIndex& parent) const {
  const auto* list = markers();
  return parent.isValid() || !list ? 0 : static_cast<int>(list->size());
}

int MarkerTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant MarkerTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Label:
      return "Label";
    case TemplatePoint:
      return kind_ == MarkerKind::attachment ? "Bone point (L, P, S mm)" : "Template (L, P, S mm)";
    case Position:
      return kind_ == MarkerKind::attachment ? "Target (L, P, S mm)" : "Scan (L, P, S mm)";
    case BoneVertex:
      return "Bone vertex";
    case Locked:
      return "Locked";
    case Error:
      return "Error (mm)";
  }
  return {};
}

QVariant MarkerTableModel::data(const QModelIndex& index, int role) const {
  const auto* list = markers();
  if (!list || index.row() >= static_cast<int>(list->size())) return {};
  const MarkerRecord& m = (*list)[index.row()];
  if (role == id_role) return QVariant::fromValue<qulonglong>(m.id);
  const int column = index.column();
  if (role == Qt::CheckStateRole && column == Locked) return m.locked ? Qt::Checked : Qt::Unchecked;
  if (role == Qt::ForegroundRole && column == Error &&
      m.id == document_->worstMarker(organ_, kind_))
    return QBrush(QColor(200, 0, 110));
  if (role == Qt::DisplayRole || role == Qt::EditRole || role == sort_role) {
    const bool sort = role == sort_role;
    switch (column) {
      case Label:
        return QString::fromStdString(m.label);
      case TemplatePoint:
        return point_text(m.template_point);
      case Position:
        return point_text(m.position);
      case BoneVertex:
        if (m.bone_vertex < 0) return sort ? QVariant(-1) : QVariant("-");
        return sort ? QVariant(m.bone_vertex)
                    : QVariant(
                          QString("%1 #%2").arg(QString::fromStdString(m.bone)).arg(m.bone_vertex));
      case Locked:
        return sort ? QVariant(m.locked) : QVariant();
      case Error:
        if (!m.hasError()) return sort ? QVariant(-1.0) : QVariant();
        return sort ? QVariant(m.error) : QVariant(QString::number(m.error, 'f', 2));
    }
  }
  return {};
}

Qt::ItemFlags MarkerTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags flags = QAbstractTableModel::flags(index);
  if (index.column() == Label) flags |= Qt::ItemIsEditable;
  if (index.column() == Locked) flags |= Qt::ItemIsUserCheckable;
  return flags;
}

bool MarkerTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  const MarkerId id = idAt(index.row());
  if (!id) return false;
  if (index.column() == Label && role == Qt::EditRole) {
    const QString label = value.toString().trimmed();
    if (label.isEmpty()) return false;
    document_->renameMarker(id, label.toStdString());
    return true;
  }
  if (index.column() == Locked && role == Qt::CheckStateRole) {
    document_->setMarkerLocked(id, value.toInt() == Qt::Checked);
    return true;
  }
  return false;
}

}  // namespace pf
