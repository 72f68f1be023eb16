/// @file
/// The version of auvlos the tools were built from (the project version in CMakeLists.txt).
#pragma once

namespace auvlos::sim {

/// e.g. "0.1.0"; written into scenario.json and campaign.json.
const char* toolVersion() noexcept;

}  // namespace auvlos::sim
