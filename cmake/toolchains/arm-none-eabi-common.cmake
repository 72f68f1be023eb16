# Shared part of the auvlos Cortex-M toolchain files. Not used on its own: the per-core
# files set AUVLOS_FW_CPU_FLAGS, AUVLOS_FW_SCALAR and the QEMU machine, then include this.
#
# Flags for every translation unit of a firmware build:
#  - no exceptions, no RTTI, no thread-safe statics, no __cxa_atexit: nothing that pulls in
#    the C++ runtime support library;
#  - -ffunction-sections -fdata-sections with --gc-sections: unused code leaves the image;
#  - -fno-math-errno: sqrt becomes one vsqrt instruction;
#  - -ffp-contract=off (also on the host side of the comparison): no fused multiply-add, so
#    host and target evaluate the same operations in the same order;
#  - EIGEN_NO_DEBUG and NDEBUG: eigen_assert would otherwise pull in __assert_func and abort.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# Compiler checks build a static library: linking a test program would need start-up code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AUVLOS_FW_COMMON_FLAGS
    "${AUVLOS_FW_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-math-errno -ffp-contract=off -DEIGEN_NO_DEBUG -DNDEBUG")
set(CMAKE_C_FLAGS_INIT "${AUVLOS_FW_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT
    "${AUVLOS_FW_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${AUVLOS_FW_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${AUVLOS_FW_CPU_FLAGS} -Wl,--gc-sections")

# Binutils next to the compiler, for the size and symbol checks.
find_program(AUVLOS_FW_NM arm-none-eabi-nm)
find_program(AUVLOS_FW_SIZE arm-none-eabi-size)
find_program(AUVLOS_FW_QEMU qemu-system-arm)

# Libraries and headers of the cross toolchain only; programs (qemu, nm) from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
