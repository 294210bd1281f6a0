#pragma once
// Shared by the importer tests: the bar fixtures of tests/data/fe/<format>/ (a 1.0 x 0.1 x 0.1 m steel
// bar, 10 x 2 x 2 bricks, 99 nodes; written by tests/data/fe/<format>/make_fixture.py with CalculiX,
// pyNastran, pyuff and scipy, committed so that the tests need no Python), RailFlex's own analysis of
// the same mesh, and the location ("line N") of an importer's error.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/base/error.h"
#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe::test {

inline std::filesystem::path fixture(const std::string& relative) {
  return std::filesystem::path(RAILFLEX_SOURCE_DIR) / "tests" / "data" / "fe" / relative;
}

// The fixtures' material (tests/data/fe/bar_fixture.py).
inline IsotropicMaterial barMaterial() {
  return {2.1e11, 0.3, 7850};
}

// RailFlex's plain hex8 (CalculiX C3D8), consistent mass, of the mesh: the same element as the
// fixtures' CalculiX matrices.
inline SystemMatrices barSystem(const Mesh& mesh) {
  AssemblyOptions o;
  o.formulation = HexFormulation::Standard;
  o.mass = MassType::Consistent;
  return assemble(mesh, barMaterial(), o);
}

inline EigenResult lowestModes(const SparseMatrix& K, const SparseMatrix& M, int count) {
  EigenOptions o;
  o.modes = count;
  return solveEigen(K, M, o);
}

// "location: message" of the InputError that `f` throws, or "no error".
inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues().at(0).location + ": " + e.issues().at(0).message;
  }
  return "no error";
}

inline std::filesystem::path writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `text` with the first occurrence of `from` replaced by `to` (the fixture must contain `from`).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "<" + from + " not found>";
  return text.replace(at, from.size(), to);
}

}  // namespace railflex::fe::test
