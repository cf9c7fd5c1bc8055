// polycrack command line (placeholder until the subcommands land).
#include <cstdio>
int main() {
  std::puts("polycrack 0.1.0");
  return 0;
}
