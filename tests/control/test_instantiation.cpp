// Explicit instantiation of every controller for float and double, so every member compiles.
#include "auvlos/control/control.hpp"

template class auvlos::AngleReferenceModel<float>;
template class auvlos::AngleReferenceModel<double>;
template class auvlos::HeadingSmc<float>;
template class auvlos::HeadingSmc<double>;
template class auvlos::PitchSmc<float>;
template class auvlos::PitchSmc<double>;
template class auvlos::DepthHold<float>;
template class auvlos::DepthHold<double>;
template class auvlos::SpeedController<float>;
template class auvlos::SpeedController<double>;
template class auvlos::LqrHeading<float>;
template class auvlos::LqrHeading<double>;
