#pragma once
// The scenario the start-in-equilibrium tests share: one free rigid wheelset (1500 kg, conical treads 1:10)
// on the given track, rolling at `speed`.
#include <nlohmann/json.hpp>

namespace railflex::testing {

inline nlohmann::json singleWheelsetScenario(const nlohmann::json& track, double speed, double end_time) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle",
           {{"wheelsets",
             {{{"name", "ws"},
               {"mass", 1500.0},
               {"inertia", {800.0, 120.0, 800.0}},
               {"radius", 0.46},
               {"conicity", 0.1},
               {"contact_distance", 1.5}}}}}},
          {"track", track},
          {"simulation", {{"speed", speed}, {"end_time", end_time}}}};
}

}  // namespace railflex::testing
