#include "core/fe/element.h"

#include <cmath>

#include <Eigen/Dense>

namespace railflex::fe {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Deriv = ShapeDerivatives;
using Shape = ShapeValues;
using BMat = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 24>;  // strain-displacement, 6 x 3n

constexpr double kHexSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

struct IntegrationPoint {
  Vec3 xi;
  double weight;
};

}  // namespace

void shapeFunctions(ElementType type, const Vec3& xi, Shape& N, Deriv& dN) {
  if (type == ElementType::Hex8) {
    N.resize(8);
    dN.resize(3, 8);
    for (int a = 0; a < 8; ++a) {
      const double s0 = 1 + kHexSign[a][0] * xi[0], s1 = 1 + kHexSign[a][1] * xi[1], s2 = 1 + kHexSign[a][2] * xi[2];
      N[a] = 0.125 * s0 * s1 * s2;
      dN(0, a) = 0.125 * kHexSign[a][0] * s1 * s2;
      dN(1, a) = 0.125 * kHexSign[a][1] * s0 * s2;
      dN(2, a) = 0.125 * kHexSign[a][2] * s0 * s1;
    }
    return;
  }
  // Wedge: area coordinates (L1 = 1 - r - s, L2 = r, L3 = s) times linear in t.
  N.resize(6);
  dN.resize(3, 6);
  const double r = xi[0], s = xi[1], t = xi[2];
  const double L[3] = {1 - r - s, r, s};
  const double dLr[3] = {-1, 1, 0}, dLs[3] = {-1, 0, 1};
  for (int h = 0; h < 2; ++h) {
    const double zt = h == 0 ? 0.5 * (1 - t) : 0.5 * (1 + t);
    const double dzt = h == 0 ? -0.5 : 0.5;
    for (int a = 0; a < 3; ++a) {
      const int k = 3 * h + a;
      N[k] = L[a] * zt;
      dN(0, k) = dLr[a] * zt;
      dN(1, k) = dLs[a] * zt;
      dN(2, k) = L[a] * dzt;
    }
  }
}

namespace {

// Integration points. Hex8: 2x2x2 Gauss ordered like the nodes (needed by the stress extrapolation).
// Wedge6: 3-point triangle rule (exact for quadratics) times 2-point Gauss.
const std::vector<IntegrationPoint>& integrationPoints(ElementType type) {
  static const std::vector<IntegrationPoint> hex = [] {
    std::vector<IntegrationPoint> p;
    const double g = 1.0 / std::sqrt(3.0);
    for (const auto& s : kHexSign) p.push_back({Vec3(s[0] * g, s[1] * g, s[2] * g), 1.0});
    return p;
  }();
  static const std::vector<IntegrationPoint> wedge = [] {
    std::vector<IntegrationPoint> p;
    const double g = 1.0 / std::sqrt(3.0);
    const double tri[3][2] = {{1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
    for (double t : {-g, g})
      for (const auto& rs : tri) p.push_back({Vec3(rs[0], rs[1], t), 1.0 / 6.0});
    return p;
  }();
  return type == ElementType::Hex8 ? hex : wedge;
}

void fillB(const Deriv& dNdx, BMat& B) {
  const int n = static_cast<int>(dNdx.cols());
  B.setZero(6, 3 * n);
  for (int a = 0; a < n; ++a) {
    const double dx = dNdx(0, a), dy = dNdx(1, a), dz = dNdx(2, a);
    B(0, 3 * a) = dx;
    B(1, 3 * a + 1) = dy;
    B(2, 3 * a + 2) = dz;
    B(3, 3 * a) = dy;
    B(3, 3 * a + 1) = dx;
    B(4, 3 * a + 1) = dz;
    B(4, 3 * a + 2) = dy;
    B(5, 3 * a) = dz;
    B(5, 3 * a + 2) = dx;
  }
}

// Strain matrices at one integration point: B (6 x 3n) and, for hex8i, G (6 x 9) of the incompatible
// modes 1 - xi_i^2, differentiated with the centre Jacobian scaled by det J0 / det J (Taylor, Beresford,
// Wilson 1976) so that the element passes the patch test.
struct PointData {
  BMat B;
  Eigen::Matrix<double, 6, 9> G;
  double detJ = 0;
};

void pointData(ElementType type, const ElementCoords& X, const Vec3& xi, bool incompatible, const Mat3& J0inv,
               double detJ0, PointData& p) {
  Shape N;
  Deriv dN;
  shapeFunctions(type, xi, N, dN);
  const Mat3 J = dN * X;  // J(i, j) = d x_j / d xi_i
  p.detJ = J.determinant();
  const Deriv dNdx = J.inverse() * dN;
  fillB(dNdx, p.B);
  if (!incompatible) return;
  Deriv dP(3, 3);
  dP.setZero();
  for (int i = 0; i < 3; ++i) dP(i, i) = -2.0 * xi[i];
  const Deriv dPdx = (detJ0 / p.detJ) * (J0inv * dP);
  BMat G;
  fillB(dPdx, G);
  p.G = G;
}

void centreJacobian(ElementType type, const ElementCoords& X, Mat3& J0inv, double& detJ0) {
  Shape N;
  Deriv dN;
  shapeFunctions(type, type == ElementType::Hex8 ? Vec3::Zero() : Vec3(1.0 / 3, 1.0 / 3, 0), N, dN);
  const Mat3 J0 = dN * X;
  detJ0 = J0.determinant();
  J0inv = J0.inverse();
}

bool usesIncompatibleModes(ElementType type, HexFormulation f) {
  return type == ElementType::Hex8 && f == HexFormulation::Incompatible;
}

}  // namespace

ElementCoords elementCoords(const Mesh& mesh, const Element& element) {
  const int n = nodeCount(element.type);
  ElementCoords X(n, 3);
  for (int a = 0; a < n; ++a) X.row(a) = mesh.nodes[element.nodes[a]].transpose();
  return X;
}

double minJacobian(ElementType type, const ElementCoords& X) {
  double m = std::numeric_limits<double>::infinity();
  Shape N;
  Deriv dN;
  for (const auto& ip : integrationPoints(type)) {
    shapeFunctions(type, ip.xi, N, dN);
    m = std::min(m, (dN * X).determinant());
  }
  return m;
}

Hex8iBlocks hex8iBlocks(const ElementCoords& X, const IsotropicMaterial& material) {
  const auto D = material.elasticity();
  Mat3 J0inv;
  double detJ0 = 0;
  centreJacobian(ElementType::Hex8, X, J0inv, detJ0);
  Hex8iBlocks b;
  b.Kuu.setZero();
  b.Kua.setZero();
  b.Kaa.setZero();
  Eigen::Matrix<double, 8, 8> m_uu = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 3> m_ua = Eigen::Matrix<double, 8, 3>::Zero();
  Eigen::Matrix3d m_aa = Eigen::Matrix3d::Zero();
  PointData p;
  Shape N;
  Deriv dN;
  for (const auto& ip : integrationPoints(ElementType::Hex8)) {
    pointData(ElementType::Hex8, X, ip.xi, true, J0inv, detJ0, p);
    const double w = ip.weight * p.detJ;
    const Eigen::Matrix<double, 6, 24> DB = D * p.B;
    b.Kuu.noalias() += w * p.B.transpose() * DB;
    b.Kua.noalias() += w * DB.transpose() * p.G;
    b.Kaa.noalias() += w * p.G.transpose() * D * p.G;
    shapeFunctions(ElementType::Hex8, ip.xi, N, dN);
    const Vec3 P = Vec3::Ones() - ip.xi.cwiseProduct(ip.xi);  // bubble values 1 - xi_i^2
    const double wm = w * material.rho;
    m_uu.noalias() += wm * N.transpose() * N;
    m_ua.noalias() += wm * N.transpose() * P.transpose();
    m_aa.noalias() += wm * P * P.transpose();
  }
  // The scalar mass blocks act on each direction alike (node-major DOFs, mode-major internal DOFs).
  b.Muu.setZero();
  b.Mua.setZero();
  b.Maa.setZero();
  for (int d = 0; d < 3; ++d) {
    for (int a = 0; a < 8; ++a) {
      for (int c = 0; c < 8; ++c) b.Muu(3 * a + d, 3 * c + d) = m_uu(a, c);
      for (int j = 0; j < 3; ++j) b.Mua(3 * a + d, 3 * j + d) = m_ua(a, j);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b.Maa(3 * i + d, 3 * j + d) = m_aa(i, j);
  }
  return b;
}

static void condenseHex8i(const Hex8iBlocks& b, IncompatibleModeMass mass, ElementMatrix& K, ElementMatrix* M) {
  // Static condensation: the internal amplitudes follow the nodal DOFs as a = T u, T = -Kaa^-1 Kau.
  const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> ldlt(b.Kaa);
  const Eigen::Matrix<double, 9, 24> T = -ldlt.solve(b.Kua.transpose());
  K = b.Kuu;
  K.noalias() += b.Kua * T;
  if (M == nullptr) return;
  *M = b.Muu;
  if (mass == IncompatibleModeMass::Omitted) return;
  // Kinetic energy of u + bubbles(T u): exact while the bubbles respond quasi-statically, well below their
  // own frequencies; coarse meshes bring these into the band (docs/fe.md, "hex8i mass").
  const Eigen::Matrix<double, 24, 24> MuaT = b.Mua * T;
  M->noalias() += MuaT + MuaT.transpose();
  M->noalias() += T.transpose() * b.Maa * T;
}

void elementStiffness(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                      HexFormulation formulation, ElementMatrix& K) {
  if (usesIncompatibleModes(type, formulation)) {
    condenseHex8i(hex8iBlocks(X, material), IncompatibleModeMass::Omitted, K, nullptr);
    return;
  }
  const int n = nodeCount(type);
  const auto D = material.elasticity();
  Mat3 J0inv;
  double detJ0 = 0;
  centreJacobian(type, X, J0inv, detJ0);
  K.setZero(3 * n, 3 * n);
  PointData p;
  for (const auto& ip : integrationPoints(type)) {
    pointData(type, X, ip.xi, false, J0inv, detJ0, p);
    const double w = ip.weight * p.detJ;
    K.noalias() += w * p.B.transpose() * (D * p.B);
  }
}

void elementMass(ElementType type, const ElementCoords& X, double rho, MassType mass_type, ElementMatrix& M) {
  const int n = nodeCount(type);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8> m = Eigen::MatrixXd::Zero(n, n);
  Shape N;
  Deriv dN;
  for (const auto& ip : integrationPoints(type)) {
    shapeFunctions(type, ip.xi, N, dN);
    const double w = ip.weight * (dN * X).determinant() * rho;
    m.noalias() += w * N.transpose() * N;
  }
  M.setZero(3 * n, 3 * n);
  for (int a = 0; a < n; ++a) {
    if (mass_type == MassType::Lumped) {
      const double row = m.row(a).sum();
      for (int d = 0; d < 3; ++d) M(3 * a + d, 3 * a + d) = row;
      continue;
    }
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < 3; ++d) M(3 * a + d, 3 * b + d) = m(a, b);
  }
}

void elementMatrices(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                     const ElementOptions& options, ElementMatrix& K, ElementMatrix& M) {
  if (usesIncompatibleModes(type, options.formulation) && options.mass == MassType::Consistent) {
    condenseHex8i(hex8iBlocks(X, material), options.incompatible_mass, K, &M);
    return;
  }
  elementStiffness(type, X, material, options.formulation, K);
  elementMass(type, X, material.rho, options.mass, M);
}

void elementNodalStress(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                        HexFormulation formulation, const ElementVector& u, ElementStress& stress) {
  const int n = nodeCount(type);
  const auto D = material.elasticity();
  const bool incompatible = usesIncompatibleModes(type, formulation);
  Mat3 J0inv;
  double detJ0 = 0;
  centreJacobian(type, X, J0inv, detJ0);
  const auto& ips = integrationPoints(type);
  Eigen::Matrix<double, 9, 1> alpha = Eigen::Matrix<double, 9, 1>::Zero();
  PointData p;
  if (incompatible) {
    Eigen::Matrix<double, 9, 1> rhs = Eigen::Matrix<double, 9, 1>::Zero();
    Eigen::Matrix<double, 9, 9> Kaa = Eigen::Matrix<double, 9, 9>::Zero();
    for (const auto& ip : ips) {
      pointData(type, X, ip.xi, true, J0inv, detJ0, p);
      const double w = ip.weight * p.detJ;
      rhs.noalias() += w * p.G.transpose() * D * (p.B * u);
      Kaa.noalias() += w * p.G.transpose() * D * p.G;
    }
    alpha = -Kaa.ldlt().solve(rhs);
  }
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 8, 6> gauss(ips.size(), 6);
  for (size_t g = 0; g < ips.size(); ++g) {
    pointData(type, X, ips[g].xi, incompatible, J0inv, detJ0, p);
    Eigen::Matrix<double, 6, 1> strain = p.B * u;
    if (incompatible) strain += p.G * alpha;
    gauss.row(g) = (D * strain).transpose();
  }
  // Extrapolation: the Gauss points form a scaled copy of the element; evaluate the shape functions of
  // that copy at the element's nodes.
  stress.setZero(n, 6);
  const double s3 = std::sqrt(3.0);
  Shape N;
  Deriv dN;
  for (int a = 0; a < n; ++a) {
    Vec3 at;
    if (type == ElementType::Hex8) {
      at = s3 * Vec3(kHexSign[a][0], kHexSign[a][1], kHexSign[a][2]);
    } else {
      const double rs[3][2] = {{0, 0}, {1, 0}, {0, 1}};
      const int k = a % 3;
      at = Vec3(2.0 * (rs[k][0] - 1.0 / 6), 2.0 * (rs[k][1] - 1.0 / 6), a < 3 ? -s3 : s3);
    }
    shapeFunctions(type, at, N, dN);
    stress.row(a) = N * gauss;
  }
}

}  // namespace railflex::fe
