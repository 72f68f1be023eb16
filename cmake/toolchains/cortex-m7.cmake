# auvlos firmware build for Cortex-M7 with a double-precision FPU: the core runs in double.
# Usage: cmake -S . -B build/fw-m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake
# (or the preset fw-m7). Tests run under qemu-system-arm -M mps2-an500.
set(AUVLOS_FW_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(AUVLOS_FW_TARGET_NAME m7)          # short name used in target and test names
set(AUVLOS_FW_SCALAR double)           # scalar the core is instantiated with
set(AUVLOS_FW_QEMU_MACHINE mps2-an500)
set(AUVLOS_FW_QEMU_CPU cortex-m7)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
