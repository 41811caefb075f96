/* rowguide.h compiled as C99 and used from C, linked against
 * librowguide.so: the header has no C++ in it and the library needs nothing
 * from a C host. */
#include <stdio.h>

#include "rowguide/rowguide.h"

static int passed = 0;
static int failed = 0;

static void check(int condition, const char* what) {
  if (condition) {
    ++passed;
    printf("ok   %s\n", what);
  } else {
    ++failed;
    printf("FAIL %s\n", what);
  }
}

int main(void) {
  /* Five samples straight down onto flat soil at the nominal 0.4 m: soil
   * only, no target. */
  rg_sample samples[5];
  rg_scan scan;
  rg_command out = {1.0, 1.0, 1};
  char error[128];
  rg_controller* c;
  int i;
  for (i = 0; i < 5; ++i) {
    samples[i].t_s = 0.01 * i;
    samples[i].angle_rad = -0.2 + 0.1 * i;
    samples[i].range_m = 0.4;
    samples[i].valid = 1;
  }
  scan.samples = samples;
  scan.count = 5u;
  scan.face = 0u;
  scan.t_s = 0.0714;

  check(rg_abi_version() == RG_ABI_VERSION, "ABI version matches the header");
  c = rg_create("mode=groove; lost_target=hold", error, sizeof error);
  check(c != NULL, "controller created from C");
  check(rg_step(c, &scan, &out) == RG_OK, "step returns RG_OK");
  check(out.target_found == 0 && out.voltage_v == 0.0, "no target on flat soil, 0 V");
  check(rg_create("mode=", error, sizeof error) == NULL, "bad config refused");
  check(error[0] != '\0', "with a reason");
  check(rg_config_help()[0] != '\0', "help text available");
  rg_destroy(c);
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
