#include "wmrnav/control/ControllerFactory.h"

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/KanayamaController.h"
#include "wmrnav/control/PurePursuit.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

std::vector<std::string> controllerNames() { return {"fuzzy", "pure_pursuit", "kanayama"}; }

std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot) {
  if (name == "fuzzy")
    return std::make_unique<FuzzyController>(robot, FuzzyController::defaultEngine());
  if (name == "pure_pursuit") return std::make_unique<PurePursuit>(robot);
  if (name == "kanayama") return std::make_unique<KanayamaController>(robot);
  std::string known;
  for (const auto& n : controllerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InvalidArgument("unknown controller '" + name + "' (known: " + known + ")");
}

}  // namespace wmrnav
