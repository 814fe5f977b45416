// Controllers by name, with default parameters: "fuzzy" (default FLL and Gains()),
// "pure_pursuit", "kanayama".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wmrnav/control/Controller.h"

namespace wmrnav {

std::vector<std::string> controllerNames();
/// Throws InvalidArgument naming the known controllers for an unknown name.
std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot);

}  // namespace wmrnav
