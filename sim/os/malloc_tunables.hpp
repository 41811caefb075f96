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
// Only a command that steps a simulation starts again (run, bench,
// sweep-case: a second start costs about 50 ms here, which a short command
// never wins back), never under a debugger or tracer, valgrind or the
// dynamic loader run as a program (they must run rowsim as it is), and a
// case a sweep, validate or tune starts is started with the tunables
// already in place (environmentForRowsimChild), so it starts once. The
// second start also binds every library's symbols at once (LD_BIND_NOW,
// 0.5 ms): a study's forked cases then find them bound, where each would
// otherwise look up, and copy the tables of, every function the study had
// not called itself.

#include <optional>
#include <string>
#include <vector>

namespace rowsim {

// What rowsim adds to GLIBC_TUNABLES.
inline constexpr const char* kRowsimMallocTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1";

// The GLIBC_TUNABLES rowsim starts with, given the caller's (nullptr when
// unset): the caller's with rowsim's appended, or nothing when the caller
// already chose a malloc tunable of its own (any glibc.malloc.* key).
std::optional<std::string> tunablesToStartWith(const char* caller_tunables);

// Whether rowsim started as `argv` starts again for its tunables: the
// commands that step a simulation (run, the default without a command,
// bench, sweep-case) and the studies (sweep, validate, tune), whose cases
// are forked copies of them and inherit the tunables in effect; not keys,
// metrics, --help, --version or model-check.
bool commandStartsAgain(int argc, const char* const* argv);

// Why this process cannot start itself again as it is (a tracer such as
// gdb or strace attached, valgrind, the dynamic loader run as a program:
// /proc/self/exe is then not rowsim), or empty when it can.
std::string cannotStartAgain();

// First thing in main. Once, for a command that starts again and where it
// can: replaces this process by the same program, the same arguments, with
// tunablesToStartWith(...) in GLIBC_TUNABLES (if that fails, carries on
// untuned). After that start, or in a child started with
// environmentForRowsimChild(): restores the caller's GLIBC_TUNABLES (and,
// after the second start, LD_BIND_NOW) for the children. Does nothing in a
// sanitizer build, whose allocator is not glibc's.
void startWithMallocTunables(int argc, char** argv);

// The environment ("NAME=value" strings) for a rowsim child of this
// process (a study's case): this process's, with rowsim's tunables already
// in GLIBC_TUNABLES and the mark by which the child restores the caller's,
// so that it starts once; the environment unchanged where no tunables
// apply (a sanitizer build, a caller's own glibc.malloc.* tunable).
std::vector<std::string> environmentForRowsimChild();

// The malloc tunables this process started with: GLIBC_TUNABLES as glibc
// read it, or a sentence when it read none, for rowsim bench and the
// run's summary.
std::string mallocTunablesInEffect();

}  // namespace rowsim
