#pragma once
// Text mesh formats (OBJ, ASCII STL, TetGen, Vega, PLY headers): line-by-line tokenizing with
// line numbers for error messages, and locale-independent number parsing and printing.
#include "core/types/mesh.h"

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace pf::mesh_formats {

class TextLines {
 public:
  // `comment` starts a comment running to the end of the line ('\0': no comments);
  // `separators` split tokens.
  TextLines(std::string path, std::string_view text, char comment = '#',
            std::string_view separators = " \t\r\v\f");

  // Advances to the next line that has at least one token; false at the end of the text.
  bool next();

  int line_number() const { return line_number_; }
  std::size_t size() const { return tokens_.size(); }
  std::string_view operator[](std::size_t i) const { return tokens_[i]; }
  const std::string& path() const { return path_; }

  // Token i as a number; throws FileError naming the line when it is missing or not a number.
  double number(std::size_t i) const;
  long integer(std::size_t i) const;
  // Token i as the number of rows a header announces: at least 1, and no more than the text has
  // bytes (each row takes at least one), so that a broken count cannot make the reader allocate
  // without bound. Throws FileError naming the line otherwise.
  long count(std::size_t i, const std::string& what) const;
  // Throws FileError naming the line when the line has fewer than `count` tokens.
  void require_tokens(std::size_t count, const std::string& what) const;

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  std::string path_;
  std::string_view text_;
  char comment_;
  std::string_view separators_;
  std::size_t position_ = 0;
  int line_number_ = 0;
  std::vector<std::string_view> tokens_;
};

// Shortest text that parses back to exactly `value`.
std::string format_number(double value);

// "x y z" of vertex v, exactly.
std::string format_coordinates(const Vertices& vertices, Eigen::Index v);

// Lines "<n> <x> <y> <z>" and "<n> <a> <b> <c> <d>", numbered from 1 and with 1-based vertex
// numbers: the bodies of TetGen's and Vega's files.
void write_numbered_vertices(std::ostream& out, const Vertices& vertices);
void write_numbered_tets(std::ostream& out, const Tetrahedra& tets);

}  // namespace pf::mesh_formats
