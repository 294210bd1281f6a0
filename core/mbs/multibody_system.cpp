#include "core/mbs/multibody_system.h"

#include "core/mbs/elastic_interface.h"

namespace railflex::mbs {

using Eigen::Vector3d;

MultibodySystem::MultibodySystem(MultibodyTree tree, std::vector<ForceElementSlot> elements, double gravity)
    : tree_(std::move(tree)), elements_(std::move(elements)), gravity_(gravity) {
  int offset = 2 * tree_.coordinateCount();
  for (auto& e : elements_) {
    e.state_offset = offset;
    offset += e.element->stateSize();
  }
  element_states_ = offset - 2 * tree_.coordinateCount();
  for (const auto& e : elements_) {
    std::array<int, 2> nodes{-1, -1};
    const std::array<int, 2> ends{e.body_a, e.body_b};
    const std::array<const Attachment*, 2> at{&e.element->attachmentA(), &e.element->attachmentB()};
    for (int i = 0; i < 2; ++i)
      if (ends[i] >= 0 && tree_.elasticIndex(ends[i]) >= 0)
        nodes[i] = nearestNode(tree_.elasticBodies()[tree_.elasticIndex(ends[i])].model->data(), at[i]->point_body);
    element_nodes_.push_back(nodes);
  }
}

MultibodyWorkspace MultibodySystem::makeWorkspace() const {
  MultibodyWorkspace ws;
  ws.tree = tree_.makeWorkspace();
  ws.wrenches.resize(tree_.bodyCount());
  ws.elements.resize(elements_.size());
  return ws;
}

void MultibodySystem::initialState(Eigen::Ref<Eigen::VectorXd> x) const {
  const int n = tree_.coordinateCount();
  tree_.initialState(x.head(n), x.segment(n, n));
  for (const auto& e : elements_)
    if (const int m = e.element->stateSize()) e.element->initialState(x.segment(e.state_offset, m));
}

Eigen::VectorXd MultibodySystem::initialState() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(stateSize());
  initialState(x);
  return x;
}

void MultibodySystem::beginEvaluation(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                      MultibodyWorkspace& ws) const {
  const int n = tree_.coordinateCount();
  tree_.kinematics(t, x.head(n), x.segment(n, n), ws.tree);
  for (int b = 0; b < tree_.bodyCount(); ++b) {
    ws.wrenches[b] = Wrench{};
    if (tree_.elasticIndex(b) < 0) ws.wrenches[b].force.z() = -tree_.bodies()[b].mass * gravity_;
  }
  ws.tree.gravity_track = Vector3d(0, 0, -gravity_);  // elastic bodies: on every node
}

void MultibodySystem::applyForceElements(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> xdot, MultibodyWorkspace& ws) const {
  auto kinematicsOf = [&](int body) -> const BodyKinematics& {
    return body < 0 ? groundKinematics() : ws.tree.bodies[body];
  };
  for (size_t i = 0; i < elements_.size(); ++i) {
    const auto& e = elements_[i];
    const int m = e.element->stateSize();
    const auto state = x.segment(e.state_offset, m);
    auto& result = ws.elements[i];
    const auto& nodes = element_nodes_[i];
    BodyKinematics moved_a, moved_b;
    const BodyKinematics& ka =
        nodes[0] >= 0 ? elementEndKinematics(e.body_a, nodes[0], ws, moved_a) : kinematicsOf(e.body_a);
    const BodyKinematics& kb =
        nodes[1] >= 0 ? elementEndKinematics(e.body_b, nodes[1], ws, moved_b) : kinematicsOf(e.body_b);
    e.element->evaluate(t, ka, kb, state, result);
    if (nodes[0] >= 0)
      applyElementEnd(e.body_a, nodes[0], result.on_a, ka, ws);
    else if (e.body_a >= 0)
      ws.wrenches[e.body_a].force += result.on_a.force, ws.wrenches[e.body_a].moment += result.on_a.moment;
    if (nodes[1] >= 0)
      applyElementEnd(e.body_b, nodes[1], result.on_b, kb, ws);
    else if (e.body_b >= 0)
      ws.wrenches[e.body_b].force += result.on_b.force, ws.wrenches[e.body_b].moment += result.on_b.moment;
    if (m) e.element->stateDerivative(t, ka, kb, state, xdot.segment(e.state_offset, m));
  }
}

void MultibodySystem::finishEvaluation(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                                       MultibodyWorkspace& ws) const {
  const int n = tree_.coordinateCount();
  xdot.head(n) = x.segment(n, n);
  tree_.accelerations(ws.wrenches, ws.tree, xdot.segment(n, n));
}

void MultibodySystem::derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                                 MultibodyWorkspace& ws) const {
  beginEvaluation(t, x, ws);
  applyForceElements(t, x, xdot, ws);
  finishEvaluation(x, xdot, ws);
}

// ---- elastic force element ends (docs/methods/elastic-body.md) ----

const BodyKinematics& MultibodySystem::elementEndKinematics(int body, int node, MultibodyWorkspace& ws,
                                                            BodyKinematics& moved) const {
  // The body frame carried along by the node's elastic translation: the attachment point then moves
  // with the node (and turns with the frame).
  const int e = tree_.elasticIndex(body);
  const auto& model = *tree_.elasticBodies()[static_cast<size_t>(e)].model;
  const auto& ew = ws.tree.elastic[static_cast<size_t>(e)];
  const auto& k = ws.tree.bodies[body];
  moved = k;
  if (model.modes() == 0) return moved;
  const auto Hk = model.data().H.middleRows(3 * node, 3);
  Vector3d u, u_rate;
  u.noalias() = Hk * ew.q.tail(model.modes());
  u_rate.noalias() = Hk * ew.qdot.tail(model.modes());
  const Vector3d offset = k.A_track_body * u;
  moved.r_track = k.r_track + offset;
  moved.v_track = k.v_track + k.omega_track.cross(offset) + k.A_track_body * u_rate;
  return moved;
}

void MultibodySystem::applyElementEnd(int body, int node, const Wrench& on_end, const BodyKinematics& moved,
                                      MultibodyWorkspace& ws) const {
  // The force acts at the node; the rest of the moment (about the node) turns the frame.
  const int e = tree_.elasticIndex(body);
  const auto& model = *tree_.elasticBodies()[static_cast<size_t>(e)].model;
  auto& ew = ws.tree.elastic[static_cast<size_t>(e)];
  const Vector3d rho_track = moved.A_track_body * model.data().rho_body[static_cast<size_t>(node)];
  model.addNodalForce(ew.A, ew.G, ew.q.tail(model.modes()), node, on_end.force, ew.Q_applied);
  const Vector3d moment = on_end.moment - rho_track.cross(on_end.force);
  ew.Q_applied.segment<3>(3) += ew.G.transpose() * (ew.A.transpose() * moment);
}

}  // namespace railflex::mbs
