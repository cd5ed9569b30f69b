// The autosave journal: edits replay onto the project as last saved, a torn last record is
// skipped with a warning, a project never saved restores too, a full disk fails clearly without
// spoiling the journal, and kill -9 loses at most the edit being written.
#include "io/file_error.h"
#include "io/project/journal.h"
#include "io/project/project.h"
#include "tests/io_project/project_test_case.h"
#include "tests/support/file_errors.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace pf {
namespace {

namespace fs = std::filesystem;
using test::expect_file_error;
using test::fresh_folder;
using test::read_text;

// Each edit applied to `project` as the app does, and appended to `journal`.
void apply_and_append(Project& project, ProjectJournal& journal,
                      const std::vector<ProjectEdit>& edits) {
  for (const ProjectEdit& edit : edits) {
    apply_edit(project, edit);
    journal.append(edit);
  }
}

// The edits of a marking session, applied to `project` as the app would and journalled.
void mark(Project& project, ProjectJournal& journal) {
  const std::vector<ProjectEdit> edits = {
      InsertMarker{"biceps", MarkerKind::icp, 1, MarkerPoint{"placed", {1, 2, 3}, false}, {}},
      ReplaceMarker{"biceps", MarkerKind::icp, 1, MarkerPoint{"moved", {1.5, 2, 3.25}, false}, {}},
      RemoveMarker{"biceps", MarkerKind::landmark, 0},
      InsertMarker{"triceps longus", MarkerKind::attachment, 0,
                   MarkerPair{"bone", {0, 1, 2}, {0, 1, 2.5}, true}, BoneVertex{"radius", 4}},
      SetOrganSettings{"triceps longus", [] {
                         FitSettings s;
                         s.max_iterations_per_stage = 3;
                         return s;
                       }()}};
  apply_and_append(project, journal, edits);
}

// The test project saved as hand.plasticfit in a folder of the test's own, its journal beside
// it: where most journal tests start.
class SavedProjectJournal : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fresh_folder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    file = (dir / "hand.plasticfit").string();
    journal_path = journal_path_for(file);
    project = test::project_in(dir);
    save_project(file, project);
  }

  ProjectJournal startJournal(JournalIo io = JournalIo::system()) const {
    return ProjectJournal::start(journal_path, file, std::move(io));
  }

  // A marking session (mark()) whose journal then ends as a killed app leaves it.
  void markThenCrash() {
    ProjectJournal journal = startJournal();
    mark(project, journal);
  }

  // Marking goes on after a restore with `edit`: what the next restore gives.
  RestoredProject resumeWith(const ProjectEdit& edit) {
    ProjectJournal resumed = ProjectJournal::resume(journal_path);
    apply_and_append(project, resumed, {edit});
    return restore_from_journal(journal_path);
  }

  fs::path dir;
  std::string file, journal_path;
  Project project;  // as saved, then as edited
};

TEST_F(SavedProjectJournal, ReplaysTheEditsOntoTheSavedProject) {
  ProjectJournal journal = startJournal();
  EXPECT_FALSE(journal_has_unsaved_edits(journal.path()));
  mark(project, journal);

  ASSERT_TRUE(journal_has_unsaved_edits(journal_path));
  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.project_path, file);
  EXPECT_EQ(restored.edits, 5u);
  EXPECT_TRUE(restored.warnings.empty());
  test::expect_same_project(project, restored.project);
  EXPECT_EQ(restored.project.organs[0].markers.icp[1].position, Eigen::Vector3d(1.5, 2, 3.25));
  EXPECT_EQ(restored.project.organs[1].settings.max_iterations_per_stage, 3);

  save_project(file, project);
  journal.restart(file);
  EXPECT_FALSE(journal_has_unsaved_edits(journal_path));
  test::expect_same_project(project, read_project(file));
}

// "Load patient bone (same vertex order)" after a restore needs every attachment's bone vertex.
TEST_F(SavedProjectJournal, AttachmentsKeepTheirBoneVertices) {
  ProjectJournal journal = startJournal();
  const MarkerPair pair{"painted", {3, 2, 1}, {3, 2, 1.5}, false};
  MarkerSet stroke;
  stroke.attachments = {pair, pair};
  const std::vector<ProjectEdit> edits = {
      InsertMarker{"biceps", MarkerKind::attachment, 1, pair, BoneVertex{"humerus", 7}},
      RemoveMarker{"biceps", MarkerKind::attachment, 0},
      ReplaceMarker{"biceps", MarkerKind::attachment, 2, pair, BoneVertex{"radius", 9}},
      InsertMarker{"triceps longus", MarkerKind::attachment, 0, pair, BoneVertex{}},
      SetMarkers{"triceps longus", stroke, {{"radius", 1}, {"radius", 2}}, std::nullopt}};
  apply_and_append(project, journal, edits);
  const std::vector<BoneVertex> biceps = {{"humerus", 7}, {"humerus", 813}, {"radius", 9}};
  ASSERT_EQ(project.organs[0].attachment_bone_vertices.size(), biceps.size());
  for (std::size_t i = 0; i < biceps.size(); ++i)
    EXPECT_EQ(project.organs[0].attachment_bone_vertices[i], biceps[i]);

  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, edits.size());
  EXPECT_TRUE(restored.warnings.empty());
  test::expect_same_project(project, restored.project);
  save_project(file, project);
  test::expect_same_project(project, read_project(file));

  // Bone vertices for another number of attachments are refused, leaving the organ as it was.
  EXPECT_THROW(apply_edit(project, SetMarkers{"biceps", stroke, {{"radius", 1}}, std::nullopt}),
               std::invalid_argument);
  EXPECT_EQ(project.organs[0].attachment_bone_vertices.size(), biceps.size());
}

// A landmark's template point is clicked, then the app is killed before its scan point: the
// restore gives back the half-placed pair; completing it is one edit.
TEST_F(SavedProjectJournal, AHalfPlacedLandmarkIsRestored) {
  ProjectJournal journal = startJournal();
  apply_and_append(project, journal,
                   {SetUnfinishedLandmark{"biceps", MarkerPoint{"L3", {0.1, 0.2, 0.3}, false}}});
  RestoredProject restored = restore_from_journal(journal_path);
  ASSERT_TRUE(restored.project.organs[0].unfinished_landmark.has_value());
  EXPECT_EQ(restored.project.organs[0].unfinished_landmark->label, "L3");
  test::expect_same_project(project, restored.project);

  MarkerSet completed = project.organs[0].markers;
  completed.landmarks.push_back({"L3", {0.1, 0.2, 0.3}, {5, 6, 7}, false});
  apply_and_append(
      project, journal,
      {SetMarkers{"biceps", completed, project.organs[0].attachment_bone_vertices, std::nullopt},
       SetUnfinishedLandmark{"triceps longus", std::nullopt}});
  restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, 3u);
  EXPECT_FALSE(restored.project.organs[0].unfinished_landmark.has_value());
  EXPECT_FALSE(restored.project.organs[1].unfinished_landmark.has_value());
  EXPECT_EQ(restored.project.organs[0].markers.landmarks.back().target, Eigen::Vector3d(5, 6, 7));
  test::expect_same_project(project, restored.project);
}

TEST_F(SavedProjectJournal, ATornLastRecordIsSkippedWithAWarning) {
  markThenCrash();
  // A sixth record cut short by the crash.
  std::ofstream(journal_path, std::ios::app) << R"({"edit":"insert_marker","organ":"bic)";

  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, 5u);
  ASSERT_EQ(restored.warnings.size(), 1u);
  EXPECT_NE(restored.warnings[0].find("line 7 is a torn record"), std::string::npos);
  test::expect_same_project(project, restored.project);

  // Marking goes on after the restore: the torn tail is cut off, not built upon.
  const RestoredProject again = resumeWith(RemoveMarker{"biceps", MarkerKind::icp, 0});
  EXPECT_EQ(again.edits, 6u);
  EXPECT_TRUE(again.warnings.empty());
  test::expect_same_project(project, again.project);
}

TEST_F(SavedProjectJournal, ABadLineEndsTheReplayAndResumeGoesOnBeforeIt) {
  markThenCrash();
  std::ofstream(journal_path, std::ios::app)
      << "{\"edit\": \"paint\"}\n"
      << R"({"edit":"remove_marker","organ":"biceps","kind":"icp","index":0})"
      << "\n";
  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, 5u);
  ASSERT_EQ(restored.warnings.size(), 1u);
  EXPECT_NE(restored.warnings[0].find("line 7 is not an edit (unknown edit 'paint'); the edits "
                                      "after it are not replayed"),
            std::string::npos);
  const RestoredProject again = resumeWith(SetMarkers{"triceps longus", {}, {}, std::nullopt});
  EXPECT_EQ(again.edits, 6u);
  EXPECT_TRUE(again.warnings.empty());
  test::expect_same_project(project, again.project);
}

TEST(ProjectJournal, RestoresAProjectNeverSaved) {
  const fs::path dir = fresh_folder("new");
  const std::string autosave = (dir / "autosave" / "untitled.journal").string();
  fs::create_directories(dir / "autosave");
  ProjectJournal journal = ProjectJournal::start(autosave, "");
  Project project;
  const Project with_organs = test::project_in(dir);
  const ProjectEdit created = SetProject{with_organs};
  apply_edit(project, created);
  journal.append(created);
  mark(project, journal);

  const RestoredProject restored = restore_from_journal(autosave);
  EXPECT_TRUE(restored.project_path.empty());
  EXPECT_EQ(restored.edits, 6u);
  EXPECT_TRUE(restored.warnings.empty());
  test::expect_same_project(project, restored.project);

  // The first save moves the journal beside the project.
  const std::string file = (dir / "first.plasticfit").string();
  save_project(file, project);
  journal.restart(file);
  EXPECT_EQ(journal.path(), journal_path_for(file));
  EXPECT_FALSE(fs::exists(autosave));
  EXPECT_FALSE(journal_has_unsaved_edits(journal.path()));
}

TEST_F(SavedProjectJournal, AFullDiskFailsClearlyAndKeepsTheJournalWhole) {
  const int full = ::open("/dev/full", O_WRONLY);
  ASSERT_GE(full, 0);
  bool disk_full = false;
  int full_calls = 0;
  JournalIo io = JournalIo::system();
  const auto system_write = io.write;
  // A full disk as the kernel reports it: the first bytes of a line go, then ENOSPC.
  io.write = [&](int fd, const void* data, std::size_t size) -> ssize_t {
    if (!disk_full) return system_write(fd, data, size);
    if (full_calls++ % 2 == 0) return system_write(fd, data, size / 2);
    return ::write(full, data, size);
  };
  ProjectJournal journal = startJournal(io);
  mark(project, journal);
  disk_full = true;
  const ProjectEdit lost = RemoveMarker{"biceps", MarkerKind::icp, 0};
  expect_file_error([&] { journal.append(lost); }, journal_path,
                    {"No space left on device", "save"});
  EXPECT_EQ(read_text(journal_path).back(), '\n');  // the half-written line was cut off again

  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, 5u);
  EXPECT_TRUE(restored.warnings.empty());
  test::expect_same_project(project, restored.project);

  disk_full = false;  // room again: the edit the user made goes in after the others
  apply_edit(project, lost);
  journal.append(lost);
  test::expect_same_project(project, restore_from_journal(journal_path).project);
  ::close(full);
}

TEST_F(SavedProjectJournal, KillDuringMarkingLosesAtMostTheLastEdit) {
  int done[2];
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The app marking: one ICP marker after another, each acknowledged once appended.
    ::close(done[0]);
    ProjectJournal journal = startJournal();
    for (int i = 0;; ++i) {
      journal.append(InsertMarker{"biceps",
                                  MarkerKind::icp,
                                  0,
                                  MarkerPoint{"m" + std::to_string(i), {1.0 * i, 0, 0}, false},
                                  {}});
      const char ack = 'x';
      if (::write(done[1], &ack, 1) != 1) ::_exit(1);
    }
  }
  ::close(done[1]);
  int acknowledged = 0;
  char ack;
  while (acknowledged < 25 && ::read(done[0], &ack, 1) == 1) ++acknowledged;
  ::kill(child, SIGKILL);
  while (::read(done[0], &ack, 1) == 1) ++acknowledged;  // acknowledged before it died
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(done[0]);
  ASSERT_TRUE(WIFSIGNALED(status));

  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_GE(restored.edits, static_cast<std::size_t>(acknowledged));
  EXPECT_LE(restored.edits, static_cast<std::size_t>(acknowledged) + 1);
  const auto& icp = restored.project.organs[0].markers.icp;
  ASSERT_EQ(icp.size(), project.organs[0].markers.icp.size() + restored.edits);
  EXPECT_EQ(icp.front().label, "m" + std::to_string(restored.edits - 1));
}

TEST(ProjectJournal, NotAJournalIsNamed) {
  const fs::path dir = fresh_folder("bad");
  const std::string path = test::write_text(dir / "x.journal", "{\"edit\": 1}\n");
  expect_file_error([&] { read_journal(path); }, path, "not a PlasticFit autosave journal");
  EXPECT_FALSE(journal_has_unsaved_edits(path));
  EXPECT_FALSE(journal_has_unsaved_edits((dir / "none.journal").string()));
  const std::string newer = test::write_text(dir / "y.journal", "{\"plasticfit_journal\": 9}\n");
  expect_file_error([&] { read_journal(newer); }, newer, "journal version 9");
}

// fuzz_project found this: a number where the header has the project's path or digest threw
// nlohmann's type_error, which named neither the journal nor the problem.
TEST(ProjectJournal, AMistypedHeaderFieldIsNamed) {
  const fs::path dir = fresh_folder("mistyped");
  const std::string digest = test::write_text(
      dir / "d.journal", "{\"plasticfit_journal\": 1, \"project\": \"\", \"project_digest\": 1}\n");
  expect_file_error([&] { restore_from_journal(digest); }, digest,
                    "its header's 'project_digest' is 1, not a text");
  const std::string project =
      test::write_text(dir / "p.journal", "{\"plasticfit_journal\": 1, \"project\": [2]}\n");
  expect_file_error([&] { restore_from_journal(project); }, project,
                    "its header's 'project' is [2], not a text");
}

// fuzz_project: "index": 1e30 was converted to an integer (undefined behaviour), -1 wrapped.
TEST_F(SavedProjectJournal, AnIndexThatIsNotAWholeNumberEndsTheReplayWithAWarning) {
  const std::pair<std::string, std::string> written_and_shown[] = {
      {"1e30", "1e+30"}, {"-1", "-1"}, {"0.5", "0.5"}, {"\"0\"", "\"0\""}};
  for (const auto& [index, shown] : written_and_shown) {
    const std::string& path = journal_path;
    { startJournal().append(RemoveMarker{"biceps", MarkerKind::icp, 0}); }
    std::ofstream(path, std::ios::app)
        << R"({"edit":"remove_marker","organ":"biceps","kind":"icp","index":)" << index << "}\n"
        << R"({"edit":"remove_marker","organ":"biceps","kind":"icp","index":0})"
        << "\n";
    const RestoredProject restored = restore_from_journal(path);
    EXPECT_EQ(restored.edits, 1u) << index;
    ASSERT_EQ(restored.warnings.size(), 1u) << index;
    EXPECT_NE(restored.warnings[0].find(path +
                                        ": warning: line 3 is not an edit ('index' must "
                                        "be a whole number from 0, not " +
                                        shown + "); the edits after it are not replayed"),
              std::string::npos)
        << restored.warnings[0];
  }
}

TEST_F(SavedProjectJournal, AnEditThatDoesNotApplyIsSkippedWithAWarning) {
  ProjectJournal journal = startJournal();
  journal.append(RemoveMarker{"deltoid", MarkerKind::icp, 0});
  journal.append(RemoveMarker{"biceps", MarkerKind::icp, 9});
  journal.append(RemoveMarker{"biceps", MarkerKind::icp, 0});
  const RestoredProject restored = restore_from_journal(journal_path);
  EXPECT_EQ(restored.edits, 1u);
  ASSERT_EQ(restored.warnings.size(), 2u);
  EXPECT_NE(restored.warnings[0].find("no organ 'deltoid'"), std::string::npos);
  EXPECT_NE(restored.warnings[1].find("has 2 ICP markers; there is no number 10"),
            std::string::npos);
}

}  // namespace
}  // namespace pf
