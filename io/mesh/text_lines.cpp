#include "io/mesh/text_lines.h"

#include "io/file_error.h"

#include <charconv>

namespace pf::mesh_formats {

TextLines::TextLines(std::string path, std::string_view text, char comment,
                     std::string_view separators)
    : path_(std::move(path)), text_(text), comment_(comment), separators_(separators) {}

bool TextLines::next() {
  tokens_.clear();
  while (tokens_.empty() && position_ < text_.size()) {
    std::size_t end = text_.find('\n', position_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(position_, end - position_);
    position_ = end + 1;
    ++line_number_;
    if (comment_ != '\0') line = line.substr(0, line.find(comment_));
    std::size_t start = line.find_first_not_of(separators_);
    while (start != std::string_view::npos) {
      const std::size_t stop = line.find_first_of(separators_, start);
      tokens_.push_back(line.substr(start, stop == std::string_view::npos ? stop : stop - start));
      start = stop == std::string_view::npos ? stop : line.find_first_not_of(separators_, stop);
    }
  }
  return !tokens_.empty();
}

namespace {
// from_chars rejects a leading '+', which some exporters write.
std::string_view without_plus(std::string_view token) {
  return token.size() > 1 && token[0] == '+' ? token.substr(1) : token;
}
}  // namespace

double TextLines::number(std::size_t i) const {
  require_tokens(i + 1, "a number");
  const std::string_view token = without_plus(tokens_[i]);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    fail("expected a number, found '" + std::string(tokens_[i]) + "'");
  }
  return value;
}

long TextLines::integer(std::size_t i) const {
  require_tokens(i + 1, "an integer");
  const std::string_view token = without_plus(tokens_[i]);
  long value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    fail("expected an integer, found '" + std::string(tokens_[i]) + "'");
  }
  return value;
}

long TextLines::count(std::size_t i, const std::string& what) const {
  const long value = integer(i);
  if (value <= 0) fail("the header announces " + std::to_string(value) + " " + what);
  if (static_cast<unsigned long>(value) > text_.size())
    fail("the header announces " + std::to_string(value) + " " + what + ", more than the " +
         std::to_string(text_.size()) + " bytes of the file can hold");
  return value;
}

void TextLines::require_tokens(std::size_t count, const std::string& what) const {
  if (tokens_.size() < count) {
    fail("expected " + what + " after '" + std::string(tokens_.back()) + "'");
  }
}

void TextLines::fail(const std::string& problem) const {
  throw FileError(path_, "line " + std::to_string(line_number_) + ": " + problem);
}

std::string format_number(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, end);
}

std::string format_coordinates(const Vertices& vertices, Eigen::Index v) {
  return format_number(vertices(v, 0)) + ' ' + format_number(vertices(v, 1)) + ' ' +
         format_number(vertices(v, 2));
}

void write_numbered_vertices(std::ostream& out, const Vertices& vertices) {
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    out << v + 1 << ' ' << format_coordinates(vertices, v) << '\n';
  }
}

void write_numbered_tets(std::ostream& out, const Tetrahedra& tets) {
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    out << t + 1;
    for (int c = 0; c < 4; ++c) out << ' ' << tets(t, c) + 1;
    out << '\n';
  }
}

}  // namespace pf::mesh_formats
