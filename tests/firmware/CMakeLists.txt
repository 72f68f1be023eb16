cmake_policy(SET CMP0110 NEW)  # test names are sentences
# Host tests of the firmware support code: the guidance-and-control tick that the firmware
# images run (apps/firmware/common) and the host-vs-target table comparison (apps/firmware/host).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auvlos_add_catch_test(test_firmware SOURCES ${sources})
target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/apps/firmware)
target_compile_options(test_firmware PRIVATE -ffp-contract=off)

# The host table program (apps/firmware/host) prints the whole table in both scalars.
if(TARGET fw_table_host)
  foreach(scalar float double)
    add_test(NAME "fw_table_host prints every row of the ${scalar} table"
             COMMAND fw_table_host --scalar ${scalar})
    set_tests_properties("fw_table_host prints every row of the ${scalar} table" PROPERTIES
                         PASS_REGULAR_EXPRESSION "table scalar=${scalar} rows=26 cols=8\n(row [^\n]*\n)*row 25 [^\n]*\n$")
  endforeach()
endif()
