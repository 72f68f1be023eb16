// The guidance-and-control core with every feature (GncMissionFull: both heading laws with the
// LQR design, depth hold, line and orbit fields), what the C API links, instantiated for the
// build's scalar: the object whose size is the committed full-core figure.
#include "common/gnc_config.hpp"

template class auvlos::Mission<AUVLOS_FW_SCALAR, auvlos::firmware::kMissionCapacity>;
