// mint-echo: a test extension for the dispatch of `mint NAME ...` (tests/core/extensions.cmake):
// prints its arguments and the MINT variable mint sets, and exits with `--exit N`'s code.
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  std::printf("args:");
  for (int i = 1; i < argc; ++i) std::printf("%s[%s]", i == 1 ? " " : "", argv[i]);
  std::printf("\n");
  const char* mint = std::getenv("MINT");
  std::printf("MINT=%s\n", mint ? mint : "(unset)");
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--exit") == 0) return std::atoi(argv[i + 1]);
  return 0;
}
