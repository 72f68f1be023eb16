// Canary image: calls malloc and free. The symbol check must name them; a ctest test expects
// exactly that, so a check that finds nothing cannot pass silently.
#include <cstdlib>

int main() {
  void* volatile p = std::malloc(16);
  std::free(p);
  return 0;
}
