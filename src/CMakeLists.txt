# auvlos::sim: the host-side simulator (plant, scenario loader, logging). It may allocate and
# throw at its edges; the core it links stays heap- and exception-free.
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # the JSON the tools write (Debian nlohmann-json3-dev)

file(GLOB_RECURSE AUVLOS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER AUVLOS_SIM_SOURCES EXCLUDE REGEX "/capi/")  # the C API is auvlos::c (top level)
add_library(auvlos_sim STATIC ${AUVLOS_SIM_SOURCES})
target_link_libraries(auvlos_sim PUBLIC auvlos::core Boost::headers yaml-cpp PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_features(auvlos_sim PUBLIC cxx_std_17)
set_property(SOURCE log/version.cpp APPEND PROPERTY COMPILE_DEFINITIONS AUVLOS_VERSION="${PROJECT_VERSION}")
# The firmware-in-the-loop host models the image with the core in the image's scalar: the same
# evaluation rules as the firmware builds (no fused multiply-add, sqrt without errno).
set_property(SOURCE fil/firmware_source.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off -fno-math-errno)
auvlos_set_warnings(auvlos_sim)
if(AUVLOS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Coverage feedback for the scenario-loader fuzzer (tests/fuzz): the loader is compiled here.
  # Programs that link the library without libFuzzer get the sanitizer runtime's no-op hooks.
  target_compile_options(auvlos_sim PRIVATE -fsanitize=fuzzer-no-link)
endif()
add_library(auvlos::sim ALIAS auvlos_sim)
set_target_properties(auvlos_sim PROPERTIES EXPORT_NAME sim)
