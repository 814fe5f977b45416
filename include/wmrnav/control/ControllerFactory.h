// The built-in controllers' parameter files; the controllers are made by name through
// ControllerRegistry ("fuzzy" = the paper's FLC, "fuzzy_ff" = FLC + curvature feed-forward, our
// extension, "pure_pursuit", "kanayama"). Each starts from its shipped parameter file,
// config/gains/<file> (fuzzy: default.yaml, others: <name>.yaml; written by the GA experiment,
// see docs/RESULTS.md), or from an explicit file.
//
// Parameter files: fuzzy, fuzzy_ff: FuzzyParams (K_* gains, optional lookahead, membership,
// rules). pure_pursuit: desired_speed, lookahead, velocity_scaled_lookahead (0/1),
// lookahead_time, min_lookahead, max_lookahead. kanayama: reference_speed, k_x, k_y, k_theta,
// max_reference_yaw_rate, max_lead. Unknown keys are errors (ParseError with file and line).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "wmrnav/control/Controller.h"
#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/FuzzyParams.h"
#include "wmrnav/control/KanayamaController.h"
#include "wmrnav/control/PurePursuit.h"

namespace wmrnav {

/// The shipped parameter file of a controller (config/gains/...).
std::string defaultParamsPath(const std::string& name);

/// The numbers of a parameter file by name (as listed above), pointing into `o`: the one name
/// table for the file reader and the GA's parameter genes (pure pursuit's 0/1
/// velocity_scaled_lookahead is a switch, not one of them).
std::vector<std::pair<std::string, double*>> numberFields(PurePursuitOptions& o);
std::vector<std::pair<std::string, double*>> numberFields(KanayamaOptions& o);

PurePursuitOptions purePursuitOptionsFromYaml(const std::string& yaml, const std::string& source,
                                              PurePursuitOptions base = PurePursuitOptions());
std::string toYaml(const PurePursuitOptions& o);
KanayamaOptions kanayamaOptionsFromYaml(const std::string& yaml, const std::string& source,
                                        KanayamaOptions base = KanayamaOptions());
std::string toYaml(const KanayamaOptions& o);

}  // namespace wmrnav
