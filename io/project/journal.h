#pragma once
// The autosave journal: every edit the app makes to a project is appended to a file beside it
// ("<project>.journal") as one line, written and fsync'd before append() returns, so a crash or
// kill -9 loses at most the edit being written. On start the app asks
// journal_has_unsaved_edits(); restore_from_journal() replays the edits onto the project as last
// saved. Saving the project (atomically) and then calling restart() empties the journal.
//
//   ProjectJournal journal = ProjectJournal::start(journal_path_for(file), file);
//   journal.append(InsertMarker{"biceps", MarkerKind::icp, 0, MarkerPoint{"p1", {1, 2, 3}}});
//   save_project(file, project);
//   journal.restart(file);
//
// A project never saved has its journal wherever the app keeps it (start(path, "")): its edits
// replay onto an empty project; restart(first_file) moves the journal beside the saved project.
// A torn last line (a write cut short) is skipped with a warning, never an error.
#include "io/project/project_edit.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace pf {

// "<project path>.journal".
std::string journal_path_for(const std::string& project_path);

// The system calls the journal writes with; tests inject failures (a full disk, a short write).
struct JournalIo {
  std::function<ssize_t(int fd, const void* data, std::size_t size)> write;
  std::function<int(int fd)> sync;
  static JournalIo system();  // ::write and ::fsync
};

class ProjectJournal {
 public:
  // A new, empty journal at `journal_path` (replacing any there) for edits on top of the
  // project saved as `project_path` ("" for a project never saved). Throws pf::FileError naming
  // the journal.
  static ProjectJournal start(const std::string& journal_path, const std::string& project_path,
                              JournalIo io = JournalIo::system());
  // Goes on appending to an existing journal (after a restore): whatever follows the last good
  // line (a torn record, or a bad line and the lines after it, which restore did not replay)
  // is cut off, so new edits follow the replayed ones.
  static ProjectJournal resume(const std::string& journal_path, JournalIo io = JournalIo::system());

  ProjectJournal(ProjectJournal&& other) noexcept;
  ProjectJournal& operator=(ProjectJournal&& other) noexcept;
  ProjectJournal(const ProjectJournal&) = delete;
  ProjectJournal& operator=(const ProjectJournal&) = delete;
  ~ProjectJournal();

  // Appends `edit` and fsyncs. Throws pf::FileError naming the journal when the line cannot be
  // written in full; the journal then still ends at the last whole edit, so later appends (once
  // the disk has room) and a restore work.
  void append(const ProjectEdit& edit);

  // The project was just saved as `project_path`: the journal starts again, empty, beside it
  // (journal_path_for(project_path)); a journal elsewhere (of a project never saved) is removed.
  void restart(const std::string& project_path);

  const std::string& path() const { return path_; }

 private:
  ProjectJournal(std::string path, JournalIo io);
  void open_for_append();

  std::string path_;
  JournalIo io_;
  int fd_ = -1;
  off_t good_size_ = 0;  // the journal up to its last whole line
};

struct JournalContents {
  std::string project_path;  // the saved project the edits apply to; empty: never saved
  std::vector<ProjectEdit> edits;
  std::vector<std::string> warnings;  // a torn last line, the project saved again since, ...
};

// Reads a journal. Throws pf::FileError naming it only when it cannot be read or its first line
// is not a journal's header; a bad line after it ends the edits there, with a warning.
JournalContents read_journal(const std::string& journal_path);

// True when a journal at `journal_path` holds at least one edit: the app offers to restore.
bool journal_has_unsaved_edits(const std::string& journal_path);

struct RestoredProject {
  Project project;
  std::string project_path;  // where it was last saved; empty: never saved
  std::size_t edits = 0;     // replayed
  std::vector<std::string> warnings;
};

// The project as last saved (read_project; an empty project when never saved) with the
// journal's edits replayed onto it. An edit that does not apply is skipped with a warning.
// Throws pf::FileError when the journal or the saved project cannot be read.
RestoredProject restore_from_journal(const std::string& journal_path);

}  // namespace pf
