#pragma once
// Comma-separated text as spreadsheets and Slicer write it: RFC 4180 quoting ("a, b", ""),
// LF or CRLF line ends, a UTF-8 byte order mark, whitespace around fields. Internal to
// io/markers: the .fcsv and CSV readers share it so both quote and report errors alike.
#include <string>
#include <vector>

namespace pf::csv {

struct Record {
  int line = 0;  // 1-based line where the record starts, for error messages
  std::vector<std::string> fields;
};

// A line starting with '#' (Slicer's .fcsv header); `text` is what follows the '#'.
struct Comment {
  int line = 0;
  std::string text;
};

struct Text {
  std::vector<Comment> comments;
  std::vector<Record> records;
};

// Splits `text`, the contents of `path`, into records, skipping blank lines. Unquoted fields
// are trimmed; quoted ones are kept as written (and may span lines). With `hash_comments`,
// lines starting with '#' are comments. Throws FileError naming `path` and the line for an
// unterminated quote or text after a closing quote.
Text split(const std::string& text, const std::string& path, bool hash_comments);

// `field` as a finite double; otherwise throws FileError "line N: <what> is not a number: ...".
double parse_number(const std::string& field, const std::string& path, int line,
                    const std::string& what);

// A 0/1 (or true/false) flag; empty is false. Otherwise throws FileError naming the line.
bool parse_flag(const std::string& field, const std::string& path, int line,
                const std::string& what);

// The shortest text that reads back as exactly `value` (at most max_digits10 digits).
std::string format_number(double value);

// `field` quoted when the reader would otherwise split, trim or misread it.
std::string quote_if_needed(const std::string& field);

std::string trimmed(const std::string& text);
std::string lowercase(std::string text);

}  // namespace pf::csv
