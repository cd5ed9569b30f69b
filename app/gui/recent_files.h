#pragma once
// The "recent files" list, kept in QSettings (most recent first, at most 10, no duplicates).
#include <QString>
#include <QStringList>

namespace pf {

QStringList recent_files();
void add_recent_file(const QString& path);
void clear_recent_files();

}  // namespace pf
