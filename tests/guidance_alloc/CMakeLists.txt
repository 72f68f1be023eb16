# Proof of no allocation: global operator new and malloc are replaced by counting versions,
# which must be alone in their executable. Eigen's runtime no-malloc guard is on as well.
auvlos_add_catch_test(test_guidance_alloc SOURCES test_guidance_alloc.cpp)
target_compile_definitions(test_guidance_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
