#include "io/markers/csv_text.h"

#include "io/file_error.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace pf::csv {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string at_line(int line, const std::string& problem) {
  return "line " + std::to_string(line) + ": " + problem;
}

// Reads records from a cursor over the text; `line` follows the cursor for error messages.
class Splitter {
 public:
  Splitter(std::string_view text, const std::string& path) : text_(text), path_(path) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }

  Text split(bool hash_comments) {
    Text out;
    while (i_ < text_.size()) {
      if (hash_comments && text_[i_] == '#') {
        out.comments.push_back(read_comment());
        continue;
      }
      Record record = read_record();
      const bool blank = record.fields.size() == 1 && record.fields[0].empty() && !last_quoted_;
      if (!blank) out.records.push_back(std::move(record));
    }
    return out;
  }

 private:
  bool at_line_end() const {
    return i_ == text_.size() || text_[i_] == '\n' ||
           (text_[i_] == '\r' && i_ + 1 < text_.size() && text_[i_ + 1] == '\n');
  }

  void skip_line_end() {
    if (i_ < text_.size() && text_[i_] == '\r') ++i_;
    if (i_ < text_.size() && text_[i_] == '\n') ++i_;
    ++line_;
  }

  Comment read_comment() {
    Comment comment{line_, {}};
    ++i_;
    while (!at_line_end()) comment.text += text_[i_++];
    skip_line_end();
    return comment;
  }

  Record read_record() {
    Record record{line_, {}};
    for (;;) {
      record.fields.push_back(read_field());
      if (at_line_end()) break;
      ++i_;  // the comma
    }
    skip_line_end();
    return record;
  }

  std::string read_field() {
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t')) ++i_;
    last_quoted_ = i_ < text_.size() && text_[i_] == '"';
    if (last_quoted_) return read_quoted_field();
    std::string field;
    while (!at_line_end() && text_[i_] != ',') field += text_[i_++];
    return trimmed(field);
  }

  std::string read_quoted_field() {
    const int first_line = line_;
    std::string field;
    ++i_;
    for (;;) {
      if (i_ == text_.size()) {
        throw FileError(path_, at_line(first_line, "a quoted field has no closing quote"));
      }
      const char c = text_[i_];
      if (c == '"' && i_ + 1 < text_.size() && text_[i_ + 1] == '"') {
        field += '"';
        i_ += 2;
      } else if (c == '"') {
        ++i_;
        break;
      } else if (c == '\r' && i_ + 1 < text_.size() && text_[i_ + 1] == '\n') {
        // A line break inside quotes reads the same whatever line ends the file was saved with.
        field += '\n';
        i_ += 2;
        ++line_;
      } else {
        if (c == '\n') ++line_;
        field += c;
        ++i_;
      }
    }
    while (i_ < text_.size() && is_blank(text_[i_]) && !at_line_end()) ++i_;
    if (!at_line_end() && text_[i_] != ',') {
      throw FileError(path_, at_line(line_, "unexpected text after a closing quote"));
    }
    return field;
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t i_ = 0;
  int line_ = 1;
  bool last_quoted_ = false;
};

}  // namespace

Text split(const std::string& text, const std::string& path, bool hash_comments) {
  return Splitter(text, path).split(hash_comments);
}

double parse_number(const std::string& field, const std::string& path, int line,
                    const std::string& what) {
  std::string_view digits(field);
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const bool whole = error == std::errc{} && end == digits.data() + digits.size();
  if (field.empty()) throw FileError(path, at_line(line, what + " is empty"));
  if (error == std::errc::result_out_of_range) {
    throw FileError(path, at_line(line, what + " is out of range: '" + field + "'"));
  }
  if (!whole || digits.empty()) {
    throw FileError(path, at_line(line, what + " is not a number: '" + field + "'"));
  }
  if (!std::isfinite(value)) {
    throw FileError(path, at_line(line, what + " is not a finite number: '" + field + "'"));
  }
  return value;
}

bool parse_flag(const std::string& field, const std::string& path, int line,
                const std::string& what) {
  const std::string value = lowercase(field);
  if (value == "1" || value == "true") return true;
  if (value == "0" || value == "false" || value.empty()) return false;
  throw FileError(path, at_line(line, what + " must be 0 or 1, not '" + field + "'"));
}

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string quote_if_needed(const std::string& field) {
  const bool needs_quotes =
      field.find_first_of(",\"\r\n") != std::string::npos ||
      (!field.empty() && (is_blank(field.front()) || is_blank(field.back()) || field[0] == '#'));
  if (!needs_quotes) return field;
  std::string quoted = "\"";
  for (const char c : field) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string trimmed(const std::string& text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && is_blank(text[begin])) ++begin;
  while (end > begin && is_blank(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace pf::csv
