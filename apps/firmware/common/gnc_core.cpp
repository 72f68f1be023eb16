// The guidance-and-control core the images fly (GncMission: the demo's feature set, no LQR
// design, no depth hold, no vector fields) on its own, instantiated for the build's scalar: the
// object whose size is the committed minimal-core figure and whose -fstack-usage frames are
// the committed stack figures.
#include "common/gnc_config.hpp"

template class auvlos::Mission<AUVLOS_FW_SCALAR, auvlos::firmware::kMissionCapacity,
                               auvlos::firmware::GncFeatures>;
