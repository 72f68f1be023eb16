// Canary image: executes an undefined instruction. The start-up code's fault handler must end
// the QEMU run with a failure; a ctest test expects exactly that.
int main() {
  __asm__ volatile("udf #0");
  return 0;
}
