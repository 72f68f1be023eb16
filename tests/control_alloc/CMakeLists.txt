# Allocation check of the controllers: Eigen's runtime no-malloc guard needs
# EIGEN_RUNTIME_NO_MALLOC in every TU of the executable (ODR), so it gets its own target.
auvlos_add_catch_test(test_control_alloc SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_no_malloc.cpp)
target_compile_definitions(test_control_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
