/// @file
/// A loaded scenario as the Python module holds it: the validated `Scenario` and the overrides
/// it was loaded with (a campaign's manifest records them).
#pragma once

#include <string>
#include <vector>

#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::python {

struct ScenarioHandle {
  sim::Scenario scenario{};             ///< validated by the loader
  std::vector<std::string> overrides;   ///< "key=value" strings applied when loading
};

}  // namespace auvlos::python
