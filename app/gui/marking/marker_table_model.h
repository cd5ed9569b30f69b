#pragma once
// One kind of marker of one organ as a table: label (editable), the template point (pairs),
// the position in the scan, the bone vertex (attachments), locked (a check box) and the error
// after a fit. Edits go to the document as undoable commands. The sort role (Qt::UserRole)
// gives numbers for the numeric columns; markers without an error sort first.
#include "app/gui/marking/marker_document.h"

#include <QAbstractTableModel>

namespace pf {

class MarkerTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Label, TemplatePoint, Position, BoneVertex, Locked, Error, ColumnCount };
  static constexpr int sort_role = Qt::UserRole;
  static constexpr int id_role = Qt::UserRole + 1;

  MarkerTableModel(MarkerDocument* document, MarkerKind kind, QObject* parent = nullptr);

  MarkerKind kind() const { return kind_; }
  int organ() const { return organ_; }
  void setOrgan(int organ);
  MarkerId idAt(int row) const;
  int rowOf(MarkerId id) const;  // -1: not in this table

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

 private:
  const std::vector<MarkerRecord>* markers() const;

  MarkerDocument* document_;
  MarkerKind kind_;
  int organ_ = -1;
};

}  // namespace pf
