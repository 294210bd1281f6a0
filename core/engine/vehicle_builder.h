#pragma once
// Compiles the vehicle of a scenario into the rail vehicle system (wheelrail/rail_vehicle_system.h): wheelsets and
// bodies become tree bodies, scenario joints become tree joints (bodies without one get a free joint to the ground),
// force elements are read from their JSON (one schema per type) and bound to their bodies.
#include <memory>

#include "core/base/error.h"
#include "core/model/scenario.h"
#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::engine {

// Builds the system; every problem goes to `issues` (JSON pointers), nullptr if there was any.
std::shared_ptr<const wheelrail::RailVehicleSystem> buildSystem(const model::Scenario& scenario, IssueList& issues);

// Every problem of a scenario document: schema, cross references and force elements, all at once.
// Perform: an elastic wheelset named by its geometry is reduced (and cached) if it is not yet, as a run
// would; Defer: the checks that need its reduced body are left for the run (the GUI checks on every edit,
// and reduces off its thread when a run starts).
enum class WheelsetReductions { Perform, Defer };
std::vector<Issue> checkScenarioDocument(const nlohmann::json& document, const std::string& file,
                                         WheelsetReductions reductions = WheelsetReductions::Perform);

}  // namespace railflex::engine
