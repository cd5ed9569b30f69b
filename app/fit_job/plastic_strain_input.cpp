#include "app/fit_job/plastic_strain_input.h"

#include "io/file_error.h"
#include "io/mesh/mesh_io.h"

#include <Eigen/Eigenvalues>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pf {

namespace {

std::string format_strain(const Vector6d& s) {
  std::ostringstream text;
  text << '"' << s(0);
  for (int k = 1; k < 6; ++k) text << ' ' << s(k);
  text << '"';
  return text.str();
}

// A plastic strain is a stretch: symmetric with positive principal stretches. det Fp > 0 alone
// would admit two negative stretches, a half-turn that is not a deformation of the material.
double smallest_principal_stretch(const Vector6d& s) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(plastic_strain_matrix(s),
                                                        Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

}  // namespace

Vector6d parse_plastic_strain(const std::string& text, const std::string& option) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream words(spaced);
  std::vector<double> values;
  for (std::string word; words >> word;) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || errno == ERANGE || !std::isfinite(value)) {
      throw std::invalid_argument(option + ": '" + word + "' is not a finite number");
    }
    values.push_back(value);
  }
  if (values.size() != 6) {
    throw std::invalid_argument(option +
                                ": expected 6 numbers s1..s6 of Fp = [s1 s2 s3; s2 s4 "
                                "s5; s3 s5 s6], got " +
                                std::to_string(values.size()));
  }
  const Vector6d s = Eigen::Map<const Vector6d>(values.data());
  const double stretch = smallest_principal_stretch(s);
  if (!(stretch > 0.0)) {
    throw std::invalid_argument(option + ": Fp = " + format_strain(s) +
                                " is not positive definite (smallest eigenvalue " +
                                std::to_string(stretch) + ")");
  }
  return s;
}

Eigen::VectorXd read_plastic_strain_field(const std::string& path, const Tetrahedra& template_tets,
                                          const std::string& template_path) {
  const Mesh field = read_mesh(path);
  if (!field.has_tets()) throw FileError(path, "the plastic strain field has no tetrahedra");
  if (field.tets.rows() != template_tets.rows()) {
    throw FileError(path, "the plastic strain field has " + std::to_string(field.tets.rows()) +
                              " tets, the template " + template_path + " has " +
                              std::to_string(template_tets.rows()));
  }
  for (Eigen::Index t = 0; t < template_tets.rows(); ++t) {
    if (field.tets.row(t) != template_tets.row(t)) {
      throw FileError(path, "tet " + std::to_string(t) + " of the plastic strain field is not " +
                                "tet " + std::to_string(t) + " of the template " + template_path +
                                " (other vertices): the field belongs to another mesh");
    }
  }
  const auto array = field.cell_data.find("s");
  if (array == field.cell_data.end() || array->second.cols() != 6) {
    throw FileError(path, "expected a cell array 's' with 6 components (s1..s6 per tet)");
  }
  const Eigen::MatrixXd& rows = array->second;
  Eigen::VectorXd s(6 * rows.rows());
  std::vector<Eigen::Index> bad;
  for (Eigen::Index t = 0; t < rows.rows(); ++t) {
    const Vector6d st = rows.row(t).transpose();
    if (!st.allFinite() || !(smallest_principal_stretch(st) > 0.0)) bad.push_back(t);
    s.segment<6>(6 * t) = st;
  }
  if (!bad.empty()) {
    throw FileError(path, "the plastic strain Fp of " + std::to_string(bad.size()) +
                              " tets is not finite and positive definite (first: tet " +
                              std::to_string(bad.front()) +
                              ", s = " + format_strain(rows.row(bad.front()).transpose()) + ")");
  }
  return s;
}

}  // namespace pf
