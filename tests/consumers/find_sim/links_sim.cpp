// Links auvlos::sim from an install prefix; the core headers come along with it.
#include <auvlos/math/angles.hpp>

int main() { return auvlos::ssa(3.0 * auvlos::kPi<double>) < 0.0 ? 0 : 1; }
