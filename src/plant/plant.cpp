// The REMUS 100 plant: BasicPlant instantiated for its model (see plant.hpp and basic_plant.ipp).
#include "auvlos/sim/plant/plant.hpp"

#include "basic_plant.ipp"

namespace auvlos::sim {

template class BasicPlant<Remus100Vehicle>;

}  // namespace auvlos::sim
