#include "auvlos/sim/log/version.hpp"

namespace auvlos::sim {

const char* toolVersion() noexcept { return AUVLOS_VERSION; }

}  // namespace auvlos::sim
