#pragma once
// A multibody system in first-order form: the tree of bodies (rigid and elastic, multibody_tree.h), the
// force elements between them (with their internal states) and gravity. It knows nothing of rails or
// wheels: loads from outside (a wheel-rail contact, a test rig) are added between the stages of an
// evaluation, as wrenches on bodies (MultibodyWorkspace::wrenches) or as generalized forces on the elastic
// coordinates (TreeWorkspace::elastic[e].Q_applied). One evaluation runs the stages
//   beginEvaluation   body kinematics at (t, x), wrenches reset to gravity;
//   (outside loads)   e.g. wheelrail::RailVehicleSystem's contacts;
//   applyForceElements force element wrenches and their state derivatives;
//   finishEvaluation  qdot and the accelerations from all wrenches.
// State vector: [q (n), qdot (n), force element states]; a composed system may append its own states.
// Immutable once built; every evaluation works in a caller-owned MultibodyWorkspace.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mbs/force_elements/force_element.h"
#include "core/mbs/multibody_tree.h"

namespace railflex::mbs {

// A force element between two tree bodies (index -1: the ground), with its internal states at
// `state_offset` in the state vector.
struct ForceElementSlot {
  std::shared_ptr<const ForceElement> element;
  int body_a = -1, body_b = -1;
  int state_offset = 0;
};

struct MultibodyWorkspace {
  TreeWorkspace tree;
  std::vector<Wrench> wrenches;              // per body: applied force and moment about its centre of mass
  std::vector<ForceElementResult> elements;  // per force element: its last evaluation
};

class MultibodySystem {
 public:
  MultibodySystem(MultibodyTree tree, std::vector<ForceElementSlot> elements, double gravity);

  // 2 n + the force elements' states.
  int stateSize() const { return 2 * tree_.coordinateCount() + element_states_; }
  const MultibodyTree& tree() const { return tree_; }
  const std::vector<ForceElementSlot>& forceElements() const { return elements_; }
  double gravity() const { return gravity_; }

  MultibodyWorkspace makeWorkspace() const;
  // Writes the first stateSize() entries of x.
  void initialState(Eigen::Ref<Eigen::VectorXd> x) const;
  Eigen::VectorXd initialState() const;

  // The stages of one evaluation (see the top of this file); x and xdot are the whole state vector.
  void beginEvaluation(double t, const Eigen::Ref<const Eigen::VectorXd>& x, MultibodyWorkspace& ws) const;
  void applyForceElements(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                          MultibodyWorkspace& ws) const;
  void finishEvaluation(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                        MultibodyWorkspace& ws) const;
  // All stages with no outside loads.
  void derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                  MultibodyWorkspace& ws) const;

 private:
  // A force element end on an elastic body acts at the node nearest to its attachment point.
  const BodyKinematics& elementEndKinematics(int body, int node, MultibodyWorkspace& ws, BodyKinematics& moved) const;
  void applyElementEnd(int body, int node, const Wrench& on_end, const BodyKinematics& moved,
                       MultibodyWorkspace& ws) const;

  MultibodyTree tree_;
  std::vector<ForceElementSlot> elements_;
  int element_states_ = 0;
  double gravity_;
  std::vector<std::array<int, 2>> element_nodes_;  // per force element: node of end a, b on an elastic body, or -1
};

}  // namespace railflex::mbs
