#pragma once
// The application's arguments: plasticfit [--demo] [--restore] [--test-script FILE]
// [PROJECT.plasticfit | VOLUME [MESH...]]
#include <QString>
#include <QStringList>

namespace pf {

struct GuiArguments {
  bool demo = false;
  QString volume;  // empty: none
  QStringList meshes;
  QString project;       // empty: none
  bool restore = false;  // restore an unsaved session without asking
  QString test_script;   // empty: none (see app/gui/session/test_script.h)
  QString error;         // non-empty: a message for the user, the arguments are unusable
};

// `arguments` as QCoreApplication::arguments() gives them (program name first).
// --help and --version are handled by QCommandLineParser (they print and exit).
GuiArguments parse_gui_arguments(const QStringList& arguments);

}  // namespace pf
