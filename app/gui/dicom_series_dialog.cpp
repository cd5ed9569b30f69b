#include "app/gui/dicom_series_dialog.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace pf {

QString choose_dicom_series(const std::vector<DicomSeriesInfo>& series, QWidget* parent) {
  QDialog dialog(parent);
  dialog.setWindowTitle("Choose a DICOM series");
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(new QLabel("This folder holds several series. Which one do you want to open?"));
  auto* list = new QListWidget;
  for (const DicomSeriesInfo& info : series) {
    const QString text = QString("#%1  %2  %3  (%4 slices)")
                             .arg(info.number)
                             .arg(QString::fromStdString(info.modality))
                             .arg(QString::fromStdString(info.description))
                             .arg(info.files);
    auto* item = new QListWidgetItem(text, list);
    item->setData(Qt::UserRole, QString::fromStdString(info.uid));
    item->setToolTip(QString::fromStdString(info.uid));
  }
  list->setCurrentRow(0);
  layout->addWidget(list);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  layout->addWidget(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  QObject::connect(list, &QListWidget::itemDoubleClicked, &dialog, &QDialog::accept);
  if (dialog.exec() != QDialog::Accepted || !list->currentItem()) return {};
  return list->currentItem()->data(Qt::UserRole).toString();
}

}  // namespace pf
