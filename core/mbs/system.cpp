#include "core/mbs/system.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/error.h"
#include "core/mbs/elastic_interface.h"
#include "core/mbs/profile_wheel_contact.h"

namespace railflex::mbs {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
// Speed of the probing rail velocity used to find the (affine) dependence of the contact force on the
// massless rail's velocity [m/s]; the force is affine in it, so the size only matters at contact loss.
constexpr double kProbeSpeed = 1e-3;

double shapeValue(const std::array<int, 4>& dofs, const std::array<double, 4>& coefficients,
                  const Eigen::Ref<const Eigen::VectorXd>& q) {
  double v = 0;
  for (int i = 0; i < 4; ++i)
    if (dofs[i] >= 0) v += coefficients[i] * q[dofs[i]];
  return v;
}

void addShapeLoad(const std::array<int, 4>& dofs, const std::array<double, 4>& coefficients, double force,
                  Eigen::VectorXd& f) {
  for (int i = 0; i < 4; ++i)
    if (dofs[i] >= 0) f[dofs[i]] += coefficients[i] * force;
}

double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}
}  // namespace

System::System(MultibodyTree tree, std::vector<WheelsetContact> wheelsets, std::vector<ForceElementSlot> elements,
               ContactSettings contact, double gravity, TrackSetup track)
    : tree_(std::move(tree)),
      wheelsets_(std::move(wheelsets)),
      elements_(std::move(elements)),
      contact_(contact),
      gravity_(gravity),
      track_(std::move(track)) {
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
  for (const auto& w : wheelsets_)
    if (w.rims && tree_.elasticIndex(w.body) < 0)
      throw InputError("", tree_.bodies()[w.body].name,
                       "an elastic wheelset's body must be an elastic body of the tree");
  if (track_.dynamics == TrackDynamics::Elastic) {
    if (!track_.elastic) throw InputError("", "/track/model/elastic", "an elastic track needs its track model");
    for (const auto& w : wheelsets_)
      if (w.rims)
        throw InputError("", "/track/model/type",
                         "elastic wheelsets on the elastic track are not coupled yet (wheelset " +
                             tree_.bodies()[w.body].name + "): use a rigid wheelset or another track model");
  } else if (track_.dynamics != TrackDynamics::Rigid) {
    if (!track_.model) throw InputError("", "/track/model", "a massless or inertial track needs its track model");
    track_dofs_ = track_.model->dofs();
    track_states_ = track_.dynamics == TrackDynamics::Inertial ? 2 * track_dofs_ : track_dofs_;
    C_ = Eigen::MatrixXd(track_.model->damping());
    K_ = Eigen::MatrixXd(track_.model->stiffness());
    if (track_.dynamics == TrackDynamics::Inertial) M_inv_ = Eigen::MatrixXd(track_.model->mass()).inverse();
    for (size_t i = 0; i < wheelsets_.size(); ++i)
      shapes_.push_back({track_.model->shapeAt(static_cast<int>(i), track::kLeftRail, 0.0),
                         track_.model->shapeAt(static_cast<int>(i), track::kRightRail, 0.0)});
    if (track_.initial_q.size() != track_dofs_) track_.initial_q = Eigen::VectorXd::Zero(track_dofs_);
  }
}

TrackFrame System::trackFrame(double s) const {
  return trackFrameAt(track_, s);
}

TrackFrame trackFrameAt(const TrackSetup& track, double s) {
  TrackFrame f;
  f.s = s;
  f.gauge = track.nominal_gauge;
  if (!track.geometry) {
    f.origin = Vector3d(s, 0, 0);
    return f;
  }
  const auto& alignment = track.geometry->alignment;
  const double clamped = std::clamp(s, 0.0, alignment.length());
  const auto p = alignment.evaluate(clamped);
  f.origin = Vector3d(p.x, p.y, p.z);
  f.heading = p.heading;
  f.gradient = p.gradient;
  f.cant_angle = p.cant_angle;
  f.gauge = p.gauge;
  if (clamped == s) {
    f.curvature = p.curvature;
    f.dcant_angle = p.dcant_angle;
    f.dgauge = p.dgauge;
  } else {  // straight continuation beyond the ends
    f.origin += (s - clamped) * Vector3d(std::cos(p.heading), std::sin(p.heading), p.gradient);
  }
  f.A_inertial_local =
      (Eigen::AngleAxisd(f.heading, Vector3d::UnitZ()) * Eigen::AngleAxisd(-std::atan(f.gradient), Vector3d::UnitY()) *
       Eigen::AngleAxisd(f.cant_angle, Vector3d::UnitX()))
          .toRotationMatrix();
  return f;
}

double System::project(const Vector3d& p, double s) const {
  if (!track_.geometry) return p.x();
  // Newton on e(s) = (p - o(s)) . t(s) = 0 in plan; e'(s) = -(1 - curvature d), d the lateral offset.
  for (int iteration = 0; iteration < 30; ++iteration) {
    const auto f = trackFrame(s);
    const Eigen::Vector2d t(std::cos(f.heading), std::sin(f.heading)), n(-t.y(), t.x());
    const Eigen::Vector2d d = p.head<2>() - f.origin.head<2>();
    // Far from the solution (1 - curvature d small or negative) a plain step still converges on curves.
    const double denominator = 1.0 - f.curvature * d.dot(n);
    const double step = d.dot(t) / (denominator > 0.5 ? denominator : 1.0);
    s += step;
    if (std::abs(step) < 1e-10) break;
  }
  return s;
}

TrackRelative System::relativeToTrack(const BodyKinematics& k, double s_guess) const {
  TrackRelative r;
  r.s = project(k.r_track, s_guess);
  const auto f = trackFrame(r.s);
  r.r_local = f.A_inertial_local.transpose() * (k.r_track - f.origin);
  r.v_local = f.A_inertial_local.transpose() * k.v_track;
  r.yaw = wrapAngle(k.angles[0] - f.heading);
  r.roll = k.angles[1] - f.cant_angle;
  return r;
}

SystemWorkspace System::makeWorkspace() const {
  SystemWorkspace ws;
  ws.tree = tree_.makeWorkspace();
  ws.wrenches.resize(tree_.bodyCount());
  ws.contacts.resize(wheelsets_.size());
  ws.elements.resize(elements_.size());
  ws.frames.resize(wheelsets_.size());
  ws.rails.resize(wheelsets_.size());
  ws.track_force = Eigen::VectorXd::Zero(track_dofs_);
  ws.profile_contact.resize(wheelsets_.size());
  for (size_t i = 0; i < wheelsets_.size(); ++i)
    if (wheelsets_[i].profile)
      ws.profile_contact[i] = std::make_shared<contact::ContactWorkspace>(*wheelsets_[i].profile);
  ws.wheel_poses.resize(wheelsets_.size());
  return ws;
}

Eigen::VectorXd System::initialState() const {
  const int n = tree_.coordinateCount();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(stateSize());
  tree_.initialState(x.head(n), x.segment(n, n));
  for (const auto& e : elements_)
    if (const int m = e.element->stateSize()) e.element->initialState(x.segment(e.state_offset, m));
  if (track_dofs_) x.segment(trackStateOffset(), track_dofs_) = track_.initial_q;
  return x;
}

RailUnderWheel System::railUnderWheel(const TrackFrame& f, const WheelsetContact& w, Side side, double s_rate,
                                      const RailPointState& rail) const {
  RailUnderWheel r;
  r.origin = f.origin;
  r.A_inertial_local = f.A_inertial_local;
  const double sigma = sideSign(side);
  double y_irr = 0, z_irr = 0, dy_irr = 0, dz_irr = 0;
  if (track_.geometry && !track_.geometry->irregularities.empty()) {
    const auto& irr = track_.geometry->irregularities;
    const auto q = irr.evaluate(f.s);
    const double end = irr.start() + irr.ds() * static_cast<double>(irr.samples(track::kChannels[0]).size() - 1);
    const bool inside = f.s >= irr.start() && f.s <= end;
    y_irr = q.value[1] + 0.5 * sigma * q.value[3];
    z_irr = q.value[0] + 0.5 * sigma * q.value[2];
    if (inside) {
      dy_irr = q.slope[1] + 0.5 * sigma * q.slope[3];
      dz_irr = q.slope[0] + 0.5 * sigma * q.slope[2];
    }
  }
  const double widening = f.gauge - track_.nominal_gauge;
  r.y = 0.5 * sigma * widening + y_irr + rail.y;
  r.z = z_irr + rail.z;
  const Matrix3d& A = f.A_inertial_local;
  r.v_material = A * Vector3d(0, rail.vy, rail.vz);
  // Rate of the crown point P(s) = o(s) + A(s) u(s) as the contact runs along s: dA/ds = A [Omega]x with
  // Omega = (cant angle', curvature sin(cant), curvature cos(cant)) in local axes (gradient changes neglected).
  const Vector3d u(0, sigma * w.geometry.contact_half_distance + r.y, r.z);
  const Vector3d du(0, 0.5 * sigma * f.dgauge + dy_irr + rail.dy_ds, dz_irr + rail.dz_ds);
  const Vector3d omega(f.dcant_angle, f.curvature * std::sin(f.cant_angle), f.curvature * std::cos(f.cant_angle));
  const Vector3d dP = A.col(0) * std::sqrt(1 + f.gradient * f.gradient) + A * (omega.cross(u) + du);
  r.v_point = r.v_material + s_rate * dP;
  return r;
}

WheelContactState System::wheelContact(size_t wheelset, Side side, const BodyKinematics& k, const RailUnderWheel& rail,
                                       SystemWorkspace& ws, Wrench& wrench) const {
  const auto& w = wheelsets_[wheelset];
  if (w.profile)
    return evaluateProfileContact(*w.profile, contact_, side, k, rail, *ws.profile_contact[wheelset], wrench);
  return evaluateConicalContact(w.geometry, contact_, side, k, rail, wrench);
}

void System::wheelsetContacts(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                              SystemWorkspace& ws) const {
  const int offset = trackStateOffset();
  const auto q_track = x.segment(offset, track_dofs_);
  const bool inertial = track_.dynamics == TrackDynamics::Inertial;
  const auto v_track = x.segment(inertial ? offset + track_dofs_ : offset, inertial ? track_dofs_ : 0);
  if (track_dofs_) ws.track_force.setZero();
  if (track_.dynamics == TrackDynamics::Elastic) {
    elasticTrackContacts(t, ws);
    return;
  }
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const auto& k = ws.tree.bodies[w.body];
    const double guess = ws.frames_valid ? ws.frames[i].s : w.s0 + w.speed * t;
    const TrackFrame f = trackFrame(project(k.r_track, guess));
    ws.frames[i] = f;
    const Eigen::Vector2d tangent(std::cos(f.heading), std::sin(f.heading)), normal(-tangent.y(), tangent.x());
    const double lateral = (k.r_track.head<2>() - f.origin.head<2>()).dot(normal);
    const double s_rate = k.v_track.head<2>().dot(tangent) / std::max(1.0 - f.curvature * lateral, 0.1);
    for (Side side : {Side::Left, Side::Right}) {
      const int r = static_cast<int>(side);
      auto& rail = ws.rails[i][r];
      rail = RailPointState{};
      BodyKinematics posed;
      const BodyKinematics& kc = contactKinematics(i, side, ws, posed);
      Wrench elastic_scratch;  // an elastic wheelset's contact force goes onto its rim nodes instead
      Wrench& on_wheelset = w.rims ? elastic_scratch : ws.wrenches[w.body];
      if (track_.dynamics == TrackDynamics::Rigid) {
        const RailUnderWheel under = railUnderWheel(f, w, side, s_rate, rail);
        ws.contacts[i][r] = wheelContact(i, side, kc, under, ws, on_wheelset);
        rail.force_local = -ws.contacts[i][r].force_track;
        if (w.rims) applyElasticContact(i, side, under, elastic_scratch, kc, ws);
        continue;
      }
      const auto& shape = shapes_[i][r];
      rail.y = shapeValue(shape.lateral_dofs, shape.lateral, q_track);
      rail.z = shapeValue(shape.vertical_dofs, shape.vertical, q_track);
      if (inertial) {
        rail.vy = shapeValue(shape.lateral_dofs, shape.lateral, v_track);
        rail.vz = shapeValue(shape.vertical_dofs, shape.vertical, v_track);
      } else {
        // Massless rail: c v + k u = F(v) per wheel and direction, with the contact force F affine in the
        // rail velocity v (normal damping, linear creep): F = F0 + J v, so (c - J) v = F0 - k u.
        const int dy = shape.lateral_dofs[0], dz = shape.vertical_dofs[0];
        auto railForce = [&](double vy, double vz) {
          RailPointState probe = rail;
          probe.vy = vy, probe.vz = vz;
          Wrench scratch;
          const auto c = wheelContact(i, side, kc, railUnderWheel(f, w, side, s_rate, probe), ws, scratch);
          return Eigen::Vector2d(-c.force_track.y(), -c.force_track.z());
        };
        const Eigen::Vector2d F0 = railForce(0, 0);
        Eigen::Matrix2d S;
        S.col(0) = -(railForce(kProbeSpeed, 0) - F0) / kProbeSpeed;
        S.col(1) = -(railForce(0, kProbeSpeed) - F0) / kProbeSpeed;
        S(0, 0) += C_(dy, dy);
        S(1, 1) += C_(dz, dz);
        const Eigen::Vector2d v =
            S.partialPivLu().solve(F0 - Eigen::Vector2d(K_(dy, dy) * rail.y, K_(dz, dz) * rail.z));
        rail.vy = v.x(), rail.vz = v.y();
        xdot[offset + dy] = rail.vy;
        xdot[offset + dz] = rail.vz;
      }
      const RailUnderWheel under = railUnderWheel(f, w, side, s_rate, rail);
      ws.contacts[i][r] = wheelContact(i, side, kc, under, ws, on_wheelset);
      rail.force_local = -ws.contacts[i][r].force_track;
      if (w.rims) applyElasticContact(i, side, under, elastic_scratch, kc, ws);
      addShapeLoad(shape.lateral_dofs, shape.lateral, rail.force_local.y(), ws.track_force);
      addShapeLoad(shape.vertical_dofs, shape.vertical, rail.force_local.z(), ws.track_force);
    }
  }
  ws.frames_valid = true;
  if (inertial) {
    ws.track_force.noalias() -= C_ * v_track;
    ws.track_force.noalias() -= K_ * q_track;
    xdot.segment(offset, track_dofs_) = v_track;
    xdot.segment(offset + track_dofs_, track_dofs_).noalias() = M_inv_ * ws.track_force;
  }
}

void System::derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                        SystemWorkspace& ws) const {
  const int n = tree_.coordinateCount();
  tree_.kinematics(t, x.head(n), x.segment(n, n), ws.tree);
  for (int b = 0; b < tree_.bodyCount(); ++b) {
    ws.wrenches[b] = Wrench{};
    if (tree_.elasticIndex(b) < 0) ws.wrenches[b].force.z() = -tree_.bodies()[b].mass * gravity_;
  }
  ws.tree.gravity_track = Vector3d(0, 0, -gravity_);  // elastic bodies: on every node
  wheelsetContacts(t, x, xdot, ws);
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
  xdot.head(n) = x.segment(n, n);
  tree_.accelerations(ws.wrenches, ws.tree, xdot.segment(n, n));
}

// ---- elastic wheelsets and elastic force element ends (docs/methods/elastic-body.md) ----

const BodyKinematics& System::contactKinematics(size_t i, Side side, SystemWorkspace& ws, BodyKinematics& posed) const {
  const auto& w = wheelsets_[i];
  const auto& k = ws.tree.bodies[w.body];
  if (!w.rims) return k;
  const int e = tree_.elasticIndex(w.body);
  const auto& ew = ws.tree.elastic[static_cast<size_t>(e)];
  const int nm = tree_.elasticBodies()[static_cast<size_t>(e)].model->modes();
  auto& pose = ws.wheel_poses[i][static_cast<int>(side)];
  pose = wheelPose(*w.rims, side, ew.q[5], ew.q.tail(nm), ew.qdot.tail(nm));
  posed = posedWheelKinematics(k, w.rims->wheel(side), pose);
  return posed;
}

void System::applyElasticContact(size_t i, Side side, const RailUnderWheel& rail, const Wrench& on_posed,
                                 const BodyKinematics& posed, SystemWorkspace& ws) const {
  const auto& w = wheelsets_[i];
  const int e = tree_.elasticIndex(w.body);
  auto& ew = ws.tree.elastic[static_cast<size_t>(e)];
  const auto& k = ws.tree.bodies[w.body];
  // Rigid part: the wrench about the posed frame's origin, moved to the body frame origin.
  ws.wrenches[w.body].force += on_posed.force;
  ws.wrenches[w.body].moment += on_posed.moment + (posed.r_track - k.r_track).cross(on_posed.force);
  const int nm = tree_.elasticBodies()[static_cast<size_t>(e)].model->modes();
  addContactModalForce(*w.rims, side, ws.wheel_poses[i][static_cast<int>(side)], ws.contacts[i][static_cast<int>(side)],
                       rail.A_inertial_local, rail.origin, k, ew.Q_applied.tail(nm));
}

const BodyKinematics& System::elementEndKinematics(int body, int node, SystemWorkspace& ws,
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

void System::applyElementEnd(int body, int node, const Wrench& on_end, const BodyKinematics& moved,
                             SystemWorkspace& ws) const {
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
