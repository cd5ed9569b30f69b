#pragma once
// `plasticfit --test-script FILE`: commands run one per line once the window is up, as a person
// would work (clicks go through the views' mouse handling), so a separate process can be
// driven and then killed by a test (or kill itself where the script says, exactly there).
// '#' starts a comment.
//   open-demo
//   open-scan FILE | open-mesh FILE         as File > Open scan / Open mesh
//   import-markers FILE                     into the active organ
//   run-fit                                 Fit > Run, until the fit has ended (result saved)
//   kill-while-fitting                      Fit > Run, and SIGKILL at its first iteration shown
//   kill                                    SIGKILL at once: a crash at exactly this point
//   tool navigate|landmark|icp|attachment
//   click axial|coronal|sagittal|3d X Y Z   scroll the slice to LPS (X, Y, Z) mm, click there
//   save-markers FILE.mrk.json              the active organ's markers
//   save-project FILE.plasticfit
//   screenshot FILE.png                     the main window
//   touch FILE                              e.g. "done" for the test to wait on
//   quit                                    ends the app at once (no "unsaved changes" prompt:
//                                           the journal keeps what was not saved)
// A command that fails prints "test-script: line N: ..." to stderr and exits with code 3.
#include <QString>

namespace pf {

class MainWindow;

void run_test_script(MainWindow& window, const QString& path);

}  // namespace pf
