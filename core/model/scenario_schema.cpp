#include "core/model/scenario_schema.h"

#include "core/model/scenario.h"
#include "core/model/track_schema.h"

namespace railflex::model {

using namespace railflex::schema;
namespace pl = railflex::plausible;

namespace {
using Spec = std::shared_ptr<const ObjectSpec>;

Spec wheelsetInitialSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "initial conditions",
      "Initial state of the wheelset relative to the track centre line.",
      {
          number("y", "m",
                 "Lateral displacement of the wheelset centre, positive to the left. With simulation.initial_state "
                 "\"equilibrium\" a non-zero y or yaw is a deliberate perturbation (e.g. to start a kinematic "
                 "oscillation): both are held at their values during the static solve and released at t = 0; with "
                 "both zero the solve finds them (e.g. the wheelset's steady curving position).")
              .defaults(0.0)
              .magnitude(pl::kOffCentre),
          number("yaw", "rad",
                 "Yaw angle about the vertical axis (held during the static solve when it or y is non-zero).")
              .defaults(0.0)
              .magnitude(pl::kAngle),
          number("vy", "m/s", "Lateral velocity (kept by the static solve).").defaults(0.0).magnitude(pl::kSpeed),
          number("yaw_rate", "rad/s", "Yaw rate (kept by the static solve).").defaults(0.0).magnitude(pl::kSpin),
      }});
}

Spec wheelsetContactSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "wheel-rail contact",
      "How the wheels touch the rails. conical: treads of the wheelset's conicity touching at its contact "
      "distance (the linear model). profile: the real wheel and rail profiles, every contact point of each "
      "wheel found by contact search (tread and flange), Kik-Piotrowski or Hertz normal contact and FASTSIM "
      "or linear Kalker creep forces (docs/methods/contact.md); the wheelset's radius is the nominal rolling "
      "radius at the taping line and its contact_distance only places the rail points of the track model.",
      {
          choice("model", {"conical", "profile"}, "Contact model.").defaults("conical"),
          text("wheel_profile", "Wheel profile: S1002 (generated) or a profile file (.prw, .ban, .txt/.csv in mm).")
              .defaults("S1002")
              .files("Wheel profiles (*.prw *.ban *.txt *.csv *.whe);;All files (*)"),
          text("rail_profile", "Rail profile: 60E1 / UIC60 (generated) or a profile file (.prr, .ban, .txt/.csv).")
              .defaults("60E1")
              .files("Rail profiles (*.prr *.ban *.txt *.csv *.rai);;All files (*)"),
          text("rail_inclination", "Rail inclination toward the track centre: none, 1:40, 1:20, 1:N or radians.")
              .defaults("1:40"),
          number("flange_back", "m", "Distance between the inner (back) faces of the two wheels.")
              .defaults(1.360)
              .range(1.0, 1.8),
          choice("normal", {"kik_piotrowski", "hertz"}, "Normal contact: Kik-Piotrowski patches or Hertz ellipses.")
              .defaults("kik_piotrowski"),
          choice("tangential", {"fastsim", "linear"}, "Creep forces: FASTSIM or Kalker's linear theory.")
              .defaults("fastsim"),
          number("friction", "", "Coefficient of friction (FASTSIM: the creep forces saturate at it).")
              .defaults(0.3)
              .range(0.0, 2.0),
      }});
}

Spec controlNodeSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "control node",
      "An output point of an elastic wheelset (docs/results.md, \"Control points\"): its elastic "
      "displacement, radial displacement, absolute acceleration and, when the .rfmodal holds stress modes, "
      "von Mises stress, interpolated between the sections around it. A rotating point turns with the wheel "
      "(the material point at the mesh node nearest to `point`); a fixed point stays at `point` in the "
      "non-spinning wheelset frame (e.g. the bottom of the rim) and the material flows through it.",
      {
          text("name", "Name of the output group (/WHEELSET/elastic/NAME/...).").isRequired(),
          vector("point", 3, "m",
                 "Rotating: a point of the wheelset body frame at the start (y along the axle, origin at the "
                 "centre); fixed: a point of the non-spinning wheelset frame (x forward, y along the axle, z up).")
              .isRequired()
              .magnitude(pl::kBodyDistance),
          choice("frame", {"rotating", "fixed"}, "Whether the point turns with the wheel or stays under the axle.")
              .defaults("rotating"),
      }});
}

Spec wheelsetReductionSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "wheelset reduction",
      "How `elastic.geometry` is reduced (Craig-Bampton, lumped mass, as `railflex reduce`).",
      {
          text("interfaces", "Interface node sets (the axle segments' names), comma-separated.")
              .defaults("journal_left,journal_right"),
          integer("fixed_interface_modes", "Fixed-interface eigenmodes kept (when fmax is 0).").defaults(20).atLeast(0),
          number("fmax", "Hz", "Keep every fixed-interface mode up to this frequency instead; 0: use the count.")
              .defaults(0.0)
              .nonNegative()
              .upTo(pl::kFrequency),
          number("damping_ratio", "", "Modal damping written into the reduced body (fraction of critical).")
              .defaults(0.01)
              .range(0.0, 1.0),
          choice("static_correction", {"tread", "none"},
                 "Static correction modes for the wheel-rail loads on the running surfaces (docs/fe.md "
                 "\"Static correction\"), as railflex reduce adds them for a wheelset file.")
              .defaults("tread"),
      }});
}

Spec elasticWheelsetSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "elastic wheelset",
      "The reduced elastic body of an elastic wheelset (type \"elastic\"): a .rfmodal file written by "
      "`railflex reduce` from a revolved wheelset mesh, or the wheelset geometry itself, reduced on first use. "
      "Mass, inertia and the modes come from the reduced body; joints on the wheelset attach at its nearest "
      "interface (e.g. the journals).",
      {
          text("modal", "The .rfmodal file, relative to the scenario file (this or `geometry`).").defaults(""),
          text("geometry",
               "A wheelset geometry file (.json, relative to the scenario) instead of `modal`: meshed and reduced "
               "on the first run and cached by the hash of its inputs (docs/scenario.md).")
              .defaults(""),
          object("reduction", wheelsetReductionSpec(), "How `geometry` is reduced."),
          integer("max_modes", "Use at most this many modes (the lowest); -1: all.").defaults(-1).atLeast(-1),
          number("fmax", "Hz", "Use only modes up to this frequency; 0: no limit.")
              .defaults(0.0)
              .nonNegative()
              .upTo(pl::kFrequency),
          number("damping_ratio", "", "Modal damping of every mode (fraction of critical); -1: the file's.")
              .defaults(-1.0)
              .range(-1.0, 1.0),
          choice("contact_forces", {"shape_functions", "inverse_distance", "pose_transpose"},
                 "How each contact patch's force reaches the mesh: the shape functions of the element under "
                 "the patch (the paper's second algorithm), the two-stage inverse-distance split over the "
                 "face's nodes (its first), or the transpose of the profile pose fit "
                 "(docs/methods/elastic-body.md section 9.3).")
              .defaults("shape_functions"),
          choice("approach", {"lagrange", "euler"},
                 "How the rotating wheel is modelled: the mesh turns with the wheel and the contact travels round "
                 "the rim (Lagrange), or the mesh stands still under the axle and the elastic field is carried "
                 "back through it before every step, so the contact stays on the bottom sections (Euler; needs "
                 "the park integrator and a revolved mesh; docs/methods/elastic-body.md section 10).")
              .defaults("lagrange"),
          choice("euler_remap", {"rotation", "interpolation", "whole_sections"},
                 "The Euler approach's carry-over of the field before every step by that step's rotation: the "
                 "modal field turned exactly (no numerical damping), or interpolated between a node and its "
                 "predecessor (the paper's; it damps the n-nodal-diameter content, and the error control sees "
                 "that); or by whole sections each time the wheel has turned one (the contact then moves across "
                 "one section between carry-overs). docs/methods/elastic-body.md section 10 compares them.")
              .defaults("rotation"),
          objectArray("control_nodes", controlNodeSpec(), "Output points (displacement, von Mises stress)."),
      }});
}

Spec wheelsetSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "wheelset",
      "A wheelset rolling on the track. A rigid wheelset has conical treads of the given conicity "
      "touching the rails at a fixed lateral distance of the contact points (the linear model of "
      "Klingel and Wickens).",
      {
          text("name", "Unique name; the result groups use it (/NAME/...).").isRequired(),
          choice("type", {"rigid", "elastic"},
                 "Rigid body wheelset, or elastic (floating frame, modes from `elastic.modal`).")
              .defaults("rigid"),
          number("mass", "kg", "Mass of a rigid wheelset (required for it; an elastic one takes its reduced body's).")
              .defaults(0.0)
              .nonNegative()
              .upTo(pl::kMass),
          vector("inertia", 3, "kg m^2",
                 "Principal moments of inertia about x (roll), y (axle) and z (yaw) of a rigid wheelset (required "
                 "for it; an elastic one takes its reduced body's).")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0}))
              .nonNegative()
              .upTo(pl::kInertia),
          number("radius", "m", "Nominal rolling radius r0.").defaults(0.46).positive().upTo(pl::kBodyDistance),
          number("conicity", "", "Conicity lambda of the treads (tangent of the cone angle).")
              .defaults(0.05)
              .positive()
              .atMost(1.0),
          number("contact_distance", "m", "Lateral distance 2 s between the left and right contact points.")
              .defaults(1.5)
              .positive()
              .upTo(pl::kBodyDistance),
          number("position", "m", "Initial distance along the track.").defaults(0.0).magnitude(pl::kTrackDistance),
          object("initial", wheelsetInitialSpec(), "Initial displacement and velocity."),
          object("contact", wheelsetContactSpec(), "Wheel-rail contact model."),
          object("elastic", elasticWheelsetSpec(), "The elastic body of an elastic wheelset (type \"elastic\")."),
      }});
}

Spec bodySpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "body",
      "A rigid body of the vehicle (car body, bogie frame, axle box). Its frame is at the centre of mass "
      "with principal axes (x forward, y left, z up). A body without a joint moves freely (6 DOF).",
      {
          text("name", "Unique name among bodies and wheelsets; force elements and joints refer to it.").isRequired(),
          number("mass", "kg", "Mass.").isRequired().atLeast(pl::kMinMass.value).upTo(pl::kMass),
          vector("inertia", 3, "kg m^2", "Principal moments of inertia about x, y, z.")
              .isRequired()
              .positive()
              .upTo(pl::kInertia),
          vector("position", 3, "m",
                 "Initial position of the centre of mass in the track frame (bodies without a joint).")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0}))
              .magnitudes({pl::kTrackDistance, pl::kBodyDistance, pl::kBodyDistance}),
          vector("box", 3, "m", "Size of the box drawn for the body when it has no visual mesh.")
              .defaults(nlohmann::json::array({1.0, 1.0, 1.0}))
              .positive()
              .upTo(pl::kBodyDistance),
          text("visual",
               "Visual mesh file (STL, OBJ, glTF, ... read with assimp), relative to the scenario; empty: the box.")
              .defaults("")
              .files("3D meshes (*.stl *.obj *.gltf *.glb *.ply *.fbx *.dae *.3ds *.off);;All files (*)"),
      }});
}

Spec prescribedSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "prescribed motion",
      "A joint motion given as a function of time: q(t) = q0 + rate t + amplitude sin(2 pi frequency t + phase).",
      {
          choice("motion", {"tx", "ty", "tz", "rz", "rx", "ry"}, "The elementary motion of the joint.").isRequired(),
          number("q0", "m or rad", "Value at t = 0.").defaults(0.0).magnitude(pl::kAngle),
          number("rate", "m/s or rad/s", "Constant rate.").defaults(0.0).magnitude(pl::kSpin),
          number("amplitude", "m or rad", "Amplitude of the harmonic part.").defaults(0.0).magnitude(pl::kBodyDistance),
          number("frequency", "Hz", "Frequency of the harmonic part.").defaults(0.0).nonNegative().upTo(pl::kFrequency),
          number("phase", "rad", "Phase of the harmonic part.").defaults(0.0).magnitude(pl::kAngle),
      }});
}

Spec jointSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "joint",
      "A joint between a parent (a body, a wheelset or the ground) and a child body. Its relative motion is "
      "made of translations along the joint frame's x, y, z (tx, ty, tz) followed by rotations about z, x, "
      "y (rz, rx, ry). The joint frame is parallel to the parent's and child's body frames. For a joint to "
      "the ground the forward speed is added to the tx rate.",
      {
          text("name", "Unique joint name.").isRequired(),
          choice("type", {"free", "revolute", "prismatic", "fixed", "generic"},
                 "free: all six motions; revolute / prismatic: rotation about / translation along `axis`; "
                 "fixed: none; generic: the motions listed in `motions`.")
              .isRequired(),
          text("parent", "Parent body, wheelset or \"ground\".").defaults("ground"),
          text("child", "Child body (from /vehicle/bodies).").isRequired(),
          vector("position_parent", 3, "m", "Joint origin in the parent's frame (track frame for the ground).")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0}))
              .magnitudes({pl::kTrackDistance, pl::kBodyDistance, pl::kBodyDistance}),
          vector("position_child", 3, "m", "Joint origin in the child's frame.")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0}))
              .magnitude(pl::kBodyDistance),
          choice("axis", {"x", "y", "z"}, "Axis of a revolute or prismatic joint.").defaults("y"),
          text("motions", "Free motions of a generic joint, separated by spaces, e.g. \"tx tz ry\".").defaults(""),
          vector("initial_position", 6, "m, rad", "Initial values of tx, ty, tz, rz, rx, ry (free motions).")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0, 0.0, 0.0, 0.0}))
              .magnitudes(
                  {pl::kTrackDistance, pl::kBodyDistance, pl::kBodyDistance, pl::kAngle, pl::kAngle, pl::kAngle}),
          vector("initial_velocity", 6, "m/s, rad/s", "Initial rates of tx, ty, tz, rz, rx, ry.")
              .defaults(nlohmann::json::array({0.0, 0.0, 0.0, 0.0, 0.0, 0.0}))
              .magnitudes({pl::kSpeed, pl::kSpeed, pl::kSpeed, pl::kSpin, pl::kSpin, pl::kSpin}),
          objectArray("prescribed", prescribedSpec(), "Motions prescribed as functions of time."),
      }});
}

Spec vehicleSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "vehicle",
      "The simulated bodies: wheelsets, other rigid bodies, the joints between them and the force elements. "
      "Wheelsets and bodies without a joint move freely, starting at the forward speed.",
      {
          objectArray("wheelsets", wheelsetSpec(), "The wheelsets; at least one.").isRequired(),
          objectArray("bodies", bodySpec(), "Other rigid bodies."),
          objectArray("joints", jointSpec(), "Joints; each body has at most one joint to its parent."),
          externalArray("force_elements", "force element",
                        "Springs, dampers, bushings, friction dampers, bump stops (docs/methods/force-elements.md)."),
      }});
}

Spec contactSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "contact",
      "Wheel-rail contact: material and creep force law.",
      {
          number("E", "Pa", "Young's modulus of wheel and rail steel.").defaults(2.1e11).positive().upTo(pl::kModulus),
          number("nu", "", "Poisson's ratio of wheel and rail steel.").defaults(0.28).nonNegative().below(0.5),
          choice("creep_model", {"kalker_linear"},
                 "Creep force law: Kalker's linear theory with the creepage coefficients of his tables.")
              .defaults("kalker_linear"),
      }});
}

Spec speedControlSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "speed_control",
      "Holding the forward speed (docs/scenario.md, \"Constant speed\").",
      {
          choice("mode", {"none", "traction"},
                 "\"none\": simulation.speed is the initial speed only and the vehicle coasts (curving resistance "
                 "slows it down). \"traction\": a PI controller on the speed error (simulation.speed minus the mean "
                 "forward velocity of the wheelsets along the track) applies a traction or braking torque about the "
                 "axle of every wheelset, an equal share of the total force each, reacting on inertial space.")
              .defaults("none"),
          number("time_constant", "s",
                 "Time constant of the speed loop for the default gains: kp = 2 m / time_constant, ki = m / "
                 "time_constant^2, with m the vehicle's mass plus its wheelsets' rotary inertia about the axle over "
                 "the radius squared (a critically damped loop, both poles at -1/time_constant).")
              .defaults(1.0)
              .positive()
              .upTo(pl::kEndTime),
          number("kp", "N s/m", "Proportional gain: traction force per speed error; absent: from time_constant.")
              .nonNegative(),
          number("ki", "N/m", "Integral gain: traction force per integrated speed error; absent: from time_constant.")
              .nonNegative(),
      }});
}

Spec simulationSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "simulation",
      "Speed, duration and integrator settings.",
      {
          number("speed", "m/s", "Forward speed of the vehicle.").defaults(10.0).positive().upTo(pl::kSpeed),
          number("end_time", "s", "Simulated duration.").defaults(5.0).positive().upTo(pl::kEndTime),
          number("output_rate", "Hz", "Output samples per second, independent of the integrator step.")
              .defaults(200.0)
              .positive()
              .upTo(pl::kOutputRate),
          choice("integrator", {"cvode_bdf", "park", "ida_dense", "ida_klu"},
                 "Integrator: \"cvode_bdf\" SUNDIALS CVODE, BDF of variable order 1-5 with Newton; \"park\" "
                 "Park's stiffly stable 2nd-order multistep method; \"ida_dense\", \"ida_klu\" SUNDIALS "
                 "IDA, BDF of order 1-5 on the residual form, dense or KLU sparse LU (docs/integrators.md).")
              .defaults("cvode_bdf"),
          number("rtol", "", "Relative error tolerance of the integrator.").defaults(1e-6).positive().atMost(0.1),
          number("atol", "", "Absolute error tolerance of the integrator (SI units of each state).")
              .defaults(1e-9)
              .positive()
              .atMost(1.0),
          number("max_step", "s", "Largest integrator step.").defaults(0.005).positive().atMost(1.0),
          number("gravity", "m/s^2", "Acceleration of gravity.").defaults(9.81).nonNegative().upTo(pl::kGravity),
          choice("initial_state", {"equilibrium", "given"},
                 "Where the run starts. \"equilibrium\": from the steady rolling equilibrium of the "
                 "vehicle on its track at the forward speed, found by a static solve before the first "
                 "step (suspension deflections, contact approaches, rail deflections, the modal "
                 "coordinates of elastic wheelsets; velocities at their steady values: the forward "
                 "speed, the wheels' pure-rolling spin, bearings that do not turn with the axle, the "
                 "curve's yaw rate), so the results show no start-up transient. A wheelset's non-zero "
                 "initial y or yaw is held during the solve (docs/methods/equilibrium.md); an "
                 "equilibrium that cannot be found fails the run with what did not settle. \"given\": "
                 "from the state the scenario writes (wheelsets resting under their own weight, bodies "
                 "where they are placed, joints at their initial values).")
              .defaults("equilibrium"),
          object("speed_control", speedControlSpec(),
                 "Speed control: coast from the initial speed (the default) or hold it with traction."),
      }});
}

Spec outputSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"output",
                 "Result file settings.",
                 {
                     path("file", "Result file (HDF5), relative to the output folder.")
                         .defaults("results.h5")
                         .files("HDF5 result files (*.h5 *.hdf5)", true),
                     number("flush_interval", "s", "Wall time between flushes of the result file to disk.")
                         .defaults(2.0)
                         .positive()
                         .upTo(pl::kFlushInterval),
                 }});
}

std::shared_ptr<const ObjectSpec> buildScenarioSchema() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"scenario",
                 "A RailFlex scenario file: one JSON object. Unknown fields are errors; absent optional fields "
                 "take their defaults. SI units throughout.",
                 {
                     choice("format", {kScenarioFormat}, "File format marker.").isRequired(),
                     integer("version", "Version of the scenario format.").isRequired().range(1, kScenarioVersion),
                     text("name", "Name of the case.").defaults(""),
                     text("description", "Free text.").defaults(""),
                     object("vehicle", vehicleSpec(), "The vehicle.").isRequired(),
                     object("track", trackObjectSpec(), "The track (docs/track.md)."),
                     object("contact", contactSpec(), "Wheel-rail contact."),
                     object("simulation", simulationSpec(), "Simulation settings."),
                     object("output", outputSpec(), "Result file."),
                 }});
}
}  // namespace

std::string scenarioReferenceMarkdown() {
  return "# Scenario file reference\n\n"
         "Generated from the schema in the code (`railflex schema --markdown`); a test keeps it in sync.\n"
         "Units are SI. Fields marked **required** have no default. See docs/scenario.md for the guide.\n" +
         toMarkdown(scenarioSchema());
}

const schema::ObjectSpec& scenarioSchema() {
  static const auto schema = buildScenarioSchema();
  return *schema;
}

}  // namespace railflex::model
