# Proof that a plant step does not allocate, for every registered vehicle: the counting
# operator new and malloc of tests/support/alloc_count.hpp, alone in their executable. The
# simulator library is built without EIGEN_RUNTIME_NO_MALLOC, so only the counters are armed
# (Eigen's heap goes through malloc and is counted too).
if(NOT TARGET auvlos::sim)
  return()
endif()
auvlos_add_catch_test(test_plant_alloc SOURCES test_plant_alloc.cpp LIBS auvlos::sim)
