#pragma once
// glibc's malloc, tuned for rowsim's working set. A long field run makes
// and drops tens of megabytes of terrain, plant meshes and BVHs a second
// on a worker thread; with glibc's defaults its first metres pay a page
// fault for every 4 KB page the process has not touched yet, on the
// worker's own arena. One arena (the main heap) grown in transparent huge
// pages takes fewer than half the faults, both starts counted, and 12 %
// less memory on a 1 km row (docs/performance.md, "rowsim's own malloc
// tunables").
//
// glibc reads its tunables from GLIBC_TUNABLES once, when a program
// starts, so rowsim starts itself again with them (same process, same
// arguments) and then gives its children the environment it was given.

#include <optional>
#include <string>

namespace rowsim {

// What rowsim adds to GLIBC_TUNABLES.
inline constexpr const char* kRowsimMallocTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1";

// The GLIBC_TUNABLES rowsim starts with, given the caller's (nullptr when
// unset): the caller's with rowsim's appended, or nothing when the caller
// already chose a malloc tunable of its own (any glibc.malloc.* key).
std::optional<std::string> tunablesToStartWith(const char* caller_tunables);

// First thing in main. Once: replaces this process by the same program,
// the same arguments, with tunablesToStartWith(...) in GLIBC_TUNABLES (if
// that fails, carries on untuned). After that start: restores the caller's
// GLIBC_TUNABLES for the children. Does nothing in a sanitizer build,
// whose allocator is not glibc's.
void startWithMallocTunables(char** argv);

// The malloc tunables this process started with: GLIBC_TUNABLES as glibc
// read it, or a sentence when it read none, for rowsim bench and the
// run's summary.
std::string mallocTunablesInEffect();

}  // namespace rowsim
