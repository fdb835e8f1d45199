// A deliberately bad firmware image: it allocates. The nm check must fail on
// it (tests/targets/CMakeLists.txt: WILL_FAIL), which shows the check can fail.
#include <cstdlib>

int main() {
  void* volatile p = std::malloc(16);
  std::free(p);
  return 0;
}
