# auvlos firmware build for Cortex-M4F: single-precision FPU, the core runs in float.
# Usage: cmake -S . -B build/fw-m4 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m4f.cmake
# (or the preset fw-m4). Tests run under qemu-system-arm -M mps2-an386.
set(AUVLOS_FW_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(AUVLOS_FW_TARGET_NAME m4)          # short name used in target and test names
set(AUVLOS_FW_SCALAR float)            # scalar the core is instantiated with
set(AUVLOS_FW_QEMU_MACHINE mps2-an386)
set(AUVLOS_FW_QEMU_CPU cortex-m4)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
