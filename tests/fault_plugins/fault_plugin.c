/*
 * A rowguide.h ABI v1 plugin that misbehaves at its fourth face (face 3),
 * or when it is made or destroyed:
 * ROWSIM_FAULT is one of the kinds below. Until then it commands 0 V, target
 * not found. Built once per kind by tests/fault_plugins/CMakeLists.txt; used by the
 * in-process safety tests (tests/scenario) and the isolation tests (tests/cosim).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rowguide/rowguide.h"

#define FAULT_SEGFAULT 1      /* dereferences a null pointer */
#define FAULT_ABORT 2         /* abort() */
#define FAULT_HANG 3          /* sleeps for ever */
#define FAULT_EXIT 4          /* exit(0), as a careless library might */
#define FAULT_NAN 5           /* commands NaN volts */
#define FAULT_QUICK_EXIT 6    /* _exit(0): no exit handler sees it */
#define FAULT_CREATE_EXIT 7   /* _exit(0) in rg_create, before any face */
#define FAULT_DESTROY_CRASH 8 /* a null store in rg_destroy, after the run */

#define FAULTY_FACE 3

struct rg_controller {
  unsigned faces;
};

uint32_t rg_abi_version(void) { return RG_ABI_VERSION; }

rg_controller* rg_create(const char* config, char* error, size_t error_len) {
  (void)config;
#if ROWSIM_FAULT == FAULT_CREATE_EXIT
  _exit(0);
#endif
  if (error != NULL && error_len > 0) error[0] = '\0';
  return calloc(1, sizeof(rg_controller));
}

int rg_step(rg_controller* c, const rg_scan* scan, rg_command* out) {
  (void)scan;
  out->voltage_v = 0.0;
  out->target_y_m = 0.0;
  out->target_found = 0;
  if (c->faces++ != FAULTY_FACE) return RG_OK;
#if ROWSIM_FAULT == FAULT_SEGFAULT
  {
    volatile int* nowhere = NULL;
    *nowhere = 1;
  }
#elif ROWSIM_FAULT == FAULT_ABORT
  abort();
#elif ROWSIM_FAULT == FAULT_HANG
  for (;;) sleep(60);
#elif ROWSIM_FAULT == FAULT_EXIT
  exit(0);
#elif ROWSIM_FAULT == FAULT_NAN
  out->voltage_v = nan("");
#elif ROWSIM_FAULT == FAULT_QUICK_EXIT
  _exit(0);
#elif ROWSIM_FAULT == FAULT_CREATE_EXIT || ROWSIM_FAULT == FAULT_DESTROY_CRASH
    /* misbehaves elsewhere */
#else
#error "ROWSIM_FAULT must name a fault"
#endif
  return RG_OK;
}

void rg_destroy(rg_controller* c) {
#if ROWSIM_FAULT == FAULT_DESTROY_CRASH
  {
    volatile int* nowhere = NULL;
    *nowhere = 1;
  }
#endif
  free(c);
}

const char* rg_config_help(void) {
  return "a fault-injecting test plugin; accepts any configuration";
}
