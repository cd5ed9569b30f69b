#include "io/project/journal.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/project/edit_json.h"
#include "io/project/project_json.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace pf {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kHeaderKey = "plasticfit_journal";
constexpr int kJournalVersion = 1;

fs::path folder_of(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().parent_path();
}

// FNV-1a of the saved project file: tells whether it was saved again after the journal began.
std::string digest_of_file(const std::string& path) {
  if (path.empty()) return {};
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const FileError&) {
    return {};
  }
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string header_line(const std::string& journal_path, const std::string& project_path) {
  json header = {{kHeaderKey, kJournalVersion}};
  header["project"] =
      project_path.empty() ? "" : portable_path(project_path, folder_of(journal_path));
  header["project_digest"] = digest_of_file(project_path);
  return header.dump() + "\n";
}

std::string error_text(int error) { return std::strerror(error); }

// A header field that is a string when present: anything else means the header was damaged, and
// nlohmann's own type_error would not name the journal.
std::string header_text(const json& header, const char* key, const std::string& journal_path) {
  const auto field = header.find(key);
  if (field == header.end()) return {};
  if (!field->is_string()) {
    throw FileError(journal_path,
                    std::string("its header's '") + key + "' is " + field->dump() + ", not a text");
  }
  return field->get<std::string>();
}

// The journal in `text`; `valid_bytes` is where its last good line ends (what resume keeps).
JournalContents parse_journal(const std::string& journal_path, const std::string& text,
                              std::size_t& valid_bytes);

}  // namespace

std::string journal_path_for(const std::string& project_path) { return project_path + ".journal"; }

JournalIo JournalIo::system() {
  return {[](int fd, const void* data, std::size_t size) { return ::write(fd, data, size); },
          [](int fd) { return ::fsync(fd); }};
}

ProjectJournal::ProjectJournal(std::string path, JournalIo io)
    : path_(std::move(path)), io_(std::move(io)) {}

ProjectJournal::ProjectJournal(ProjectJournal&& other) noexcept
    : path_(std::move(other.path_)),
      io_(std::move(other.io_)),
      fd_(other.fd_),
      good_size_(other.good_size_) {
  other.fd_ = -1;
}

ProjectJournal& ProjectJournal::operator=(ProjectJournal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    io_ = std::move(other.io_);
    fd_ = other.fd_;
    good_size_ = other.good_size_;
    other.fd_ = -1;
  }
  return *this;
}

ProjectJournal::~ProjectJournal() {
  if (fd_ >= 0) ::close(fd_);
}

ProjectJournal ProjectJournal::start(const std::string& journal_path,
                                     const std::string& project_path, JournalIo io) {
  ProjectJournal journal(journal_path, std::move(io));
  const std::string header = header_line(journal_path, project_path);
  write_file_atomically(journal_path, [&](std::ostream& out) { out << header; });
  journal.open_for_append();
  return journal;
}

ProjectJournal ProjectJournal::resume(const std::string& journal_path, JournalIo io) {
  ProjectJournal journal(journal_path, std::move(io));
  journal.open_for_append();
  return journal;
}

// Opens the journal and cuts off anything after its last good line (a torn write), so that
// new edits follow the ones a restore replays.
void ProjectJournal::open_for_append() {
  std::size_t valid_bytes = 0;
  parse_journal(path_, read_text_file(path_), valid_bytes);
  good_size_ = static_cast<off_t>(valid_bytes);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) throw FileError(path_, "cannot open the journal: " + error_text(errno));
  if (::ftruncate(fd_, good_size_) != 0 || ::lseek(fd_, good_size_, SEEK_SET) < 0) {
    throw FileError(path_, "cannot append to the journal: " + error_text(errno));
  }
}

void ProjectJournal::append(const ProjectEdit& edit) {
  const std::string line = edit_json(edit, folder_of(path_)).dump() + "\n";
  // After a failed append the file may end in part of a line: cut it off first.
  if (::lseek(fd_, 0, SEEK_CUR) != good_size_) {
    if (::ftruncate(fd_, good_size_) == 0) ::lseek(fd_, good_size_, SEEK_SET);
  }
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = io_.write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      if (::ftruncate(fd_, good_size_) == 0) ::lseek(fd_, good_size_, SEEK_SET);
      throw FileError(path_,
                      "cannot record the edit in the autosave journal: " + error_text(error) +
                          " (the edit is kept in memory; save the "
                          "project to keep it on disk)");
    }
    written += static_cast<std::size_t>(n);
  }
  if (io_.sync(fd_) != 0) {
    const int error = errno;
    throw FileError(path_, "cannot flush the autosave journal to disk: " + error_text(error));
  }
  good_size_ += static_cast<off_t>(line.size());
}

void ProjectJournal::restart(const std::string& project_path) {
  const std::string new_path = journal_path_for(project_path);
  ProjectJournal fresh = start(new_path, project_path, io_);
  if (fs::absolute(new_path).lexically_normal() != fs::absolute(path_).lexically_normal()) {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  *this = std::move(fresh);
}

namespace {

JournalContents parse_journal(const std::string& journal_path, const std::string& text,
                              std::size_t& valid_bytes) {
  valid_bytes = 0;
  const fs::path dir = folder_of(journal_path);
  JournalContents contents;
  std::size_t begin = 0;
  std::size_t line_number = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    const std::string line = text.substr(begin, end == std::string::npos ? end : end - begin);
    ++line_number;
    const bool whole = end != std::string::npos;
    begin = whole ? end + 1 : text.size();
    if (line_number == 1) {
      json header;
      try {
        header = json::parse(line);
      } catch (const json::exception&) {
      }
      if (!whole || !header.is_object() || !header.contains(kHeaderKey)) {
        throw FileError(journal_path,
                        "not a PlasticFit autosave journal (its first line is not "
                        "a journal header)");
      }
      if (header[kHeaderKey] != kJournalVersion) {
        throw FileError(journal_path, "journal version " + header[kHeaderKey].dump() +
                                          " is not supported (this PlasticFit reads version " +
                                          std::to_string(kJournalVersion) + ")");
      }
      const std::string project = header_text(header, "project", journal_path);
      contents.project_path = project.empty() ? project : resolved_path(project, dir);
      const std::string digest = header_text(header, "project_digest", journal_path);
      if (!project.empty() && digest_of_file(contents.project_path) != digest) {
        contents.warnings.push_back(journal_path + ": warning: " + contents.project_path +
                                    " was changed after these edits began; they are replayed "
                                    "onto it as it is now");
      }
      valid_bytes = begin;
      continue;
    }
    try {
      if (!whole) throw std::invalid_argument("cut short");
      contents.edits.push_back(edit_from_json(json::parse(line), dir));
      valid_bytes = begin;
    } catch (const std::exception& e) {
      contents.warnings.push_back(
          journal_path + ": warning: line " + std::to_string(line_number) +
          (whole ? " is not an edit (" + std::string(e.what()) + ")"
                 : " is a torn record (the write was cut short); that last edit is lost") +
          (whole && begin < text.size() ? "; the edits after it are not replayed" : ""));
      break;
    }
  }
  return contents;
}

}  // namespace

JournalContents read_journal(const std::string& journal_path) {
  std::size_t valid_bytes = 0;
  return parse_journal(journal_path, read_text_file(journal_path), valid_bytes);
}

bool journal_has_unsaved_edits(const std::string& journal_path) {
  std::error_code error;
  if (!fs::is_regular_file(journal_path, error)) return false;
  try {
    return !read_journal(journal_path).edits.empty();
  } catch (const FileError&) {
    return false;
  }
}

RestoredProject restore_from_journal(const std::string& journal_path) {
  JournalContents contents = read_journal(journal_path);
  RestoredProject restored;
  restored.project_path = contents.project_path;
  restored.warnings = std::move(contents.warnings);
  if (!restored.project_path.empty()) {
    restored.project = read_project(restored.project_path, restored.warnings);
  }
  for (std::size_t i = 0; i < contents.edits.size(); ++i) {
    try {
      apply_edit(restored.project, contents.edits[i]);
      ++restored.edits;
    } catch (const std::invalid_argument& e) {
      restored.warnings.push_back(journal_path + ": warning: edit " + std::to_string(i + 1) +
                                  " does not apply and was skipped: " + e.what());
    }
  }
  return restored;
}

}  // namespace pf
