# Host tests of the firmware support code: the guidance-and-control tick that the firmware
# images run (apps/firmware/common) and the host-vs-target table comparison (apps/firmware/host).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auvlos_add_catch_test(test_firmware SOURCES ${sources})
target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/apps/firmware)
target_compile_options(test_firmware PRIVATE -ffp-contract=off)
