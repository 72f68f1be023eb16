// The guidance-and-control core on its own, instantiated for the build's scalar: the object
// whose size (.text/.data/.bss) and -fstack-usage frames are the committed core figures.
#include "common/gnc_config.hpp"

template class auvlos::Mission<AUVLOS_FW_SCALAR, auvlos::firmware::kMissionCapacity>;
