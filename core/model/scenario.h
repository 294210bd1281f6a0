#pragma once
// The scenario: the editable description of one simulation case, read from and written to the
// JSON scenario file (docs/scenario.md). Plain data; the engine finalizes it into a Model.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/base/error.h"

namespace railflex::model {

inline constexpr const char* kScenarioFormat = "railflex-scenario";
inline constexpr int kScenarioVersion = 1;

struct WheelsetInitial {
  double y = 0;         // lateral displacement of the wheelset centre [m], positive left
  double yaw = 0;       // yaw angle about z [rad]
  double vy = 0;        // lateral velocity [m/s]
  double yaw_rate = 0;  // [rad/s]
};

// The wheel-rail contact of a wheelset: conical treads (radius, conicity, contact_distance of the
// wheelset) or real wheel and rail profiles (multipoint contact, docs/methods/contact.md).
struct WheelsetContactSpec {
  std::string model = "conical";          // conical | profile
  std::string wheel_profile = "S1002";    // S1002 or a profile file (relative to the scenario)
  std::string rail_profile = "60E1";      // 60E1 / UIC60 or a profile file
  std::string rail_inclination = "1:40";  // none, 1:40, 1:20, 1:N or radians
  double flange_back = 1.360;             // distance between the wheels' back faces [m]
  std::string normal = "kik_piotrowski";  // kik_piotrowski | hertz
  std::string tangential = "fastsim";     // fastsim | linear
  double friction = 0.3;                  // coefficient of friction (FASTSIM saturation)
};

// An output point of an elastic wheelset (the nearest mesh node).
struct ControlNodeSpec {
  std::string name;
  Eigen::Vector3d point =
      Eigen::Vector3d::Zero();     // rotating: wheelset body frame at the start; fixed: non-spinning [m]
  std::string frame = "rotating";  // rotating (turns with the wheel) | fixed (stays under the axle)
};

// The reduced elastic body of an elastic wheelset.
// How an elastic wheelset's geometry is reduced when the scenario names the geometry (not a .rfmodal).
struct WheelsetReductionSpec {
  std::string interfaces = "journal_left,journal_right";  // interface node sets, comma-separated
  int fixed_interface_modes = 20;
  double fmax = 0;                          // > 0: every fixed-interface mode up to this frequency instead [Hz]
  double damping_ratio = 0.01;              // modal damping written into the reduced body
  std::string static_correction = "tread";  // tread | none (fe::StaticCorrection)
};

struct ElasticWheelsetSpec {
  std::string modal;     // .rfmodal file, relative to the scenario file
  std::string geometry;  // or a wheelset geometry file (.json), reduced on first use and cached
  WheelsetReductionSpec reduction;
  int max_modes = -1;                              // -1: all
  double fmax = 0;                                 // [Hz], 0: no limit
  double damping_ratio = -1;                       // -1: the file's
  std::string contact_forces = "shape_functions";  // shape_functions | inverse_distance | pose_transpose
  std::string approach = "lagrange";               // lagrange (the mesh turns) | euler (the mesh stands still)
  std::string euler_remap = "rotation";            // euler: rotation | interpolation (the paper's) | whole_sections
  std::vector<ControlNodeSpec> control_nodes;
};

struct WheelsetSpec {
  std::string name;
  std::string type = "rigid";
  double mass = 0;                                    // [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // principal, about x, y (axle), z [kg m^2]
  double radius = 0.46;                               // nominal rolling radius r0 [m]
  double conicity = 0.05;                             // equivalent conicity lambda of the conical treads [-]
  double contact_distance = 1.5;                      // lateral distance of the two contact points, 2 s [m]
  double position = 0;                                // initial distance along the track s [m]
  WheelsetInitial initial;
  WheelsetContactSpec contact;
  ElasticWheelsetSpec elastic;  // type "elastic" only; mass and inertia then come from the .rfmodal
};

// A rigid body of the vehicle other than a wheelset (car body, bogie frame, axle box, ...).
struct BodySpec {
  std::string name;
  double mass = 0;                                     // [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();   // principal moments about x, y, z [kg m^2]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // initial centre of mass, track frame [m]
  Eigen::Vector3d box = Eigen::Vector3d(1, 1, 1);      // size of the box drawn for it [m]
  std::string visual;  // optional visual mesh file (STL, OBJ, glTF ...), relative to the scenario
};

// Prescribed motion q(t) = q0 + rate t + amplitude sin(2 pi frequency t + phase) of one joint motion.
struct PrescribedSpec {
  std::string motion;  // tx ty tz rz rx ry
  double q0 = 0, rate = 0, amplitude = 0, frequency = 0, phase = 0;
};

struct JointSpec {
  std::string name;
  std::string type;  // free | revolute | prismatic | fixed | generic
  std::string parent = "ground";
  std::string child;
  Eigen::Vector3d position_parent = Eigen::Vector3d::Zero();  // joint origin in the parent frame [m]
  Eigen::Vector3d position_child = Eigen::Vector3d::Zero();   // joint origin in the child frame [m]
  std::string axis = "y";                                     // revolute / prismatic axis of the joint frame: x, y or z
  std::string motions;                                        // generic: the free motions, e.g. "tx tz ry"
  std::array<double, 6> initial_position{};                   // tx ty tz rz rx ry [m, rad]
  std::array<double, 6> initial_velocity{};                   // [m/s, rad/s]
  std::vector<PrescribedSpec> prescribed;
};

// The `track` object (schema: core/model/track_schema.h; read into the route, irregularities and track
// model by core/track, track::readScenarioTrack). The fields below are the values the view and the
// contact use; toJson writes them back into `object`.
struct TrackSpec {
  nlohmann::json object = nlohmann::json::object();  // the normalized track object (every field)
  std::string model = "rigid";                       // model/type: rigid | massless | inertial | elastic
  double rail_head_radius = 0.3;                     // transverse radius of the rail crown [m]
  double sleeper_spacing = 0.6;                      // model/elastic/sleeper_spacing, also drawn in the view [m]
  double length = 100;                               // length of track shown in the 3D view [m]
};

struct ContactSpec {
  double E = 2.1e11;  // Young's modulus of wheel and rail [Pa]
  double nu = 0.28;   // Poisson's ratio
  std::string creep_model = "kalker_linear";
};

// simulation.speed_control (docs/scenario.md "Constant speed"): "none" lets the vehicle coast from its initial
// speed; "traction" holds simulation.speed with a PI controller on the speed error that drives every wheelset
// with an equal share of a traction/braking torque about its axle.
struct SpeedControlSpec {
  std::string mode = "none";
  double time_constant = 1;  // of the speed loop, for the default gains [s]
  std::optional<double> kp;  // proportional gain [N/(m/s)]; absent: 2 m / time_constant
  std::optional<double> ki;  // integral gain [N/m]; absent: m / time_constant^2
};

struct SimulationSpec {
  double speed = 10;         // forward speed [m/s]
  double end_time = 5;       // [s]
  double output_rate = 200;  // output samples per second [Hz]
  std::string integrator = "cvode_bdf";
  double rtol = 1e-6;
  double atol = 1e-9;
  double max_step = 0.005;  // [s]
  double gravity = 9.81;    // [m/s^2]
  // equilibrium: the run starts from the vehicle's steady rolling equilibrium on its track (a static solve
  // before the first step, core/engine/equilibrium.h); given: from the state the scenario writes.
  std::string initial_state = "equilibrium";
  SpeedControlSpec speed_control;
};

struct OutputSpec {
  std::string file = "results.h5";  // result file name, relative to the output folder
  double flush_interval = 2;        // wall seconds between flushes of the result file
};

struct Scenario {
  std::string name;
  std::string description;
  std::vector<WheelsetSpec> wheelsets;
  std::vector<BodySpec> bodies;
  std::vector<JointSpec> joints;
  // Force elements as written in the file (validated by the engine, which knows their types).
  nlohmann::json force_elements = nlohmann::json::array();
  TrackSpec track;
  ContactSpec contact;
  SimulationSpec simulation;
  OutputSpec output;

  std::filesystem::path file;  // where it was read from (relative paths inside resolve against it)
};

// The complete track object: `object` with the fields of TrackSpec written into it (what a run uses).
nlohmann::json trackDocument(const TrackSpec& track);
// Validates a scenario document; throws InputError listing every problem with its JSON pointer.
Scenario scenarioFromJson(const nlohmann::json& document, const std::string& file = {});
// Reads and validates a scenario file.
Scenario loadScenario(const std::filesystem::path& file);
// The complete document of a scenario (every field, defaults included).
nlohmann::json toJson(const Scenario& scenario);
// Writes the scenario atomically.
void saveScenario(const Scenario& scenario, const std::filesystem::path& file);
// Every problem of a document, without throwing (for `railflex validate` and the GUI).
std::vector<Issue> validateScenario(const nlohmann::json& document, const std::string& file = {});

}  // namespace railflex::model
