#pragma once
// The application's arguments: plasticfit [--demo] [VOLUME] [MESH...]
#include <QString>
#include <QStringList>

namespace pf {

struct GuiArguments {
  bool demo = false;
  QString volume;  // empty: none
  QStringList meshes;
  QString error;  // non-empty: a message for the user, the arguments are unusable
};

// `arguments` as QCoreApplication::arguments() gives them (program name first).
// --help and --version are handled by QCommandLineParser (they print and exit).
GuiArguments parse_gui_arguments(const QStringList& arguments);

}  // namespace pf
