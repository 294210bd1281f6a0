#include "core/fe/assembly.h"

#include <cmath>
#include <mutex>

#if __has_include(<tbb/parallel_for.h>)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#define RAILFLEX_FE_TBB 1
#endif

namespace railflex::fe {
namespace {

// Runs body(begin, end) over [0, n) in chunks, in parallel when TBB is there.
template <class Body>
void forChunks(int n, const Body& body) {
#ifdef RAILFLEX_FE_TBB
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 512),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
#else
  body(0, n);
#endif
}

// Triplet offsets: element e owns a contiguous block, so threads write disjoint ranges.
std::vector<size_t> tripletOffsets(const Mesh& mesh) {
  std::vector<size_t> offset(mesh.elements.size() + 1, 0);
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const size_t n = 3 * nodeCount(mesh.elements[e].type);
    offset[e + 1] = offset[e] + n * n;
  }
  return offset;
}

}  // namespace

SystemMatrices assemble(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& options) {
  const auto offset = tripletOffsets(mesh);
  std::vector<Eigen::Triplet<double>> tk(offset.back()), tm(offset.back());
  forChunks(mesh.elementCount(), [&](int begin, int end) {
    ElementMatrix Ke, Me;
    for (int e = begin; e < end; ++e) {
      const auto& el = mesh.elements[e];
      const auto X = elementCoords(mesh, el);
      elementMatrices(el.type, X, material, options, Ke, Me);
      const int n = nodeCount(el.type);
      size_t t = offset[e];
      for (int a = 0; a < 3 * n; ++a) {
        const int row = 3 * el.nodes[a / 3] + a % 3;
        for (int b = 0; b < 3 * n; ++b, ++t) {
          const int col = 3 * el.nodes[b / 3] + b % 3;
          tk[t] = {row, col, Ke(a, b)};
          tm[t] = {row, col, Me(a, b)};
        }
      }
    }
  });
  SystemMatrices s;
  const int n = mesh.dofCount();
  s.K.resize(n, n);
  s.M.resize(n, n);
  s.K.setFromTriplets(tk.begin(), tk.end());
  tk = {};
  s.M.setFromTriplets(tm.begin(), tm.end());
  s.M.prune(0.0);
  return s;
}

Eigen::VectorXd lumpedNodalMasses(const Mesh& mesh, double rho) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(mesh.nodeCount());
  ElementMatrix Me;
  for (const auto& el : mesh.elements) {
    elementMass(el.type, elementCoords(mesh, el), rho, MassType::Lumped, Me);
    for (int a = 0; a < nodeCount(el.type); ++a) m[el.nodes[a]] += Me(3 * a, 3 * a);
  }
  return m;
}

Eigen::Matrix<double, Eigen::Dynamic, 6> nodalStress(const Mesh& mesh, const IsotropicMaterial& material,
                                                     HexFormulation formulation, const Eigen::VectorXd& u) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> sum = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(mesh.nodeCount(), 6);
  Eigen::VectorXi count = Eigen::VectorXi::Zero(mesh.nodeCount());
  ElementStress s;
  ElementVector ue;
  for (const auto& el : mesh.elements) {
    const int n = nodeCount(el.type);
    ue.resize(3 * n);
    for (int a = 0; a < n; ++a) ue.segment<3>(3 * a) = u.segment<3>(3 * el.nodes[a]);
    elementNodalStress(el.type, elementCoords(mesh, el), material, formulation, ue, s);
    for (int a = 0; a < n; ++a) {
      sum.row(el.nodes[a]) += s.row(a);
      ++count[el.nodes[a]];
    }
  }
  for (int k = 0; k < mesh.nodeCount(); ++k)
    if (count[k] > 0) sum.row(k) /= count[k];
  return sum;
}

double vonMises(const Eigen::Matrix<double, 1, 6>& s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

}  // namespace railflex::fe
