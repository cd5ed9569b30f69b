#pragma once
// File dialogs that start where the user last chose a file or folder in any of them (kept in
// QSettings), as ITK-SNAP and 3D Slicer do, rather than in the process's working folder.
#include <QString>
#include <QStringList>

class QWidget;

namespace pf {

// The folder the next dialog starts in: the last one chosen, else the home folder.
QString dialog_folder();
// The folder of `path` (a file, or a folder itself) becomes dialog_folder().
void remember_dialog_folder(const QString& path);

// Each returns what the user chose (empty: cancelled) and remembers its folder.
QString choose_open_file(QWidget* parent, const QString& title, const QString& filter);
QStringList choose_open_files(QWidget* parent, const QString& title, const QString& filter);
// `suggested`: a path kept as it is when absolute, else a name put in dialog_folder().
QString choose_save_file(QWidget* parent, const QString& title, const QString& suggested,
                         const QString& filter);
QString choose_folder(QWidget* parent, const QString& title);

}  // namespace pf
