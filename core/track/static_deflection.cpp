#include "core/track/static_deflection.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

namespace railflex::track {

StaticDeflection staticDeflection(const TrackModel& model, const std::vector<double>& wheel_load) {
  const int count = static_cast<int>(wheel_load.size());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  for (int i = 0; i < count; ++i)
    for (int rail : {kLeftRail, kRightRail}) addPointLoad(model.shapeAt(i, rail, 0.0), 0.0, -wheel_load[i], 0.0, f);
  StaticDeflection d;
  const Eigen::MatrixXd K(model.stiffness());
  d.q = K.ldlt().solve(f);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dofs());
  for (int i = 0; i < count; ++i)
    d.rail_drop.push_back(-0.5 * (railMotion(model.shapeAt(i, kLeftRail, 0.0), d.q, zero).z +
                                  railMotion(model.shapeAt(i, kRightRail, 0.0), d.q, zero).z));
  return d;
}

StaticDeflection staticDeflection(const ElasticTrack& track, std::span<const RailPointLoad> loads) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(track.dofs());
  for (const auto& load : loads) track.addPointLoad(track.shapeAt(load.rail, load.x), load.fy, load.fz, 0.0, f);
  StaticDeflection d;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> statics(track.stiffness());
  d.q = statics.solve(f);
  if (track.spec().pad.table_deflection.size() >= 2) {
    Eigen::VectorXd load(f.size());
    d.converged = false;
    for (int iteration = 0; iteration < 200 && !d.converged; ++iteration) {
      load = f;
      track.addPadNonlinearity(d.q, load);
      const Eigen::VectorXd next = statics.solve(load);
      d.converged = (next - d.q).lpNorm<Eigen::Infinity>() <= 1e-12 * next.lpNorm<Eigen::Infinity>();
      d.q = next;
    }
  }
  return d;
}

StaticDeflection staticDeflection(const ElasticTrack& track, const std::vector<double>& x,
                                  const std::vector<double>& wheel_load) {
  std::vector<RailPointLoad> loads;
  for (size_t i = 0; i < x.size(); ++i)
    for (int rail : {kLeftRail, kRightRail}) loads.push_back({rail, x[i], 0.0, -wheel_load[i]});
  StaticDeflection d = staticDeflection(track, loads);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(track.dofs());
  for (size_t i = 0; i < x.size(); ++i)
    d.rail_drop.push_back(-0.5 * (railMotion(track.shapeAt(kLeftRail, x[i]), d.q, zero).z +
                                  railMotion(track.shapeAt(kRightRail, x[i]), d.q, zero).z));
  return d;
}

}  // namespace railflex::track
