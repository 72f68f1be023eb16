# auvlos_single_precision_fpu(<var>): <var> is ON when the C compiler targets an FPU with single
# but not double precision (ACLE __ARM_FP bit 2 set, bit 3 clear), OFF otherwise. Only
# compiles (a static-library check), so it works under any cross toolchain.
function(auvlos_single_precision_fpu out)
  if(DEFINED CACHE{AUVLOS_SINGLE_PRECISION_FPU})
    set(${out} ${AUVLOS_SINGLE_PRECISION_FPU} PARENT_SCOPE)
    return()
  endif()
  set(src "${CMAKE_BINARY_DIR}${CMAKE_FILES_DIRECTORY}/auvlos_fpu_check.c")
  file(WRITE "${src}" [=[
#if !defined(__ARM_FP) || !(__ARM_FP & 4) || (__ARM_FP & 8)
#error "not a single-precision-only FPU"
#endif
int auvlos_fpu_check;
]=])
  set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
  try_compile(sp "${CMAKE_BINARY_DIR}${CMAKE_FILES_DIRECTORY}/auvlos_fpu_check" "${src}")
  set(AUVLOS_SINGLE_PRECISION_FPU ${sp} CACHE INTERNAL "the target FPU is single precision only")
  message(STATUS "auvlos: single-precision-only FPU: ${sp} (AUVLOS_C_FLOAT default)")
  set(${out} ${sp} PARENT_SCOPE)
endfunction()
