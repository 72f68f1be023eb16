// Canary image: executes an undefined instruction. The start-up code's fault handler must end
// the QEMU run through its own path (AUVLOS_FW_FAULT_MARKER, exit status 1); ctest checks
// exactly that (cmake/run_qemu.cmake -DEXPECT_FAULT=ON). Were the handler to return, main
// would return 0 and the check would fail; were it to hang, the 60 s limit would.
int main() {
  __asm__ volatile("udf #0");
  return 0;
}
