#pragma once
// How many CPUs this process may run on: its affinity mask, which a batch
// system such as Slurm narrows to a job's allocation (the machine's core
// count says nothing of that).

namespace rowsim {

// At least 1.
int cpusAvailable();

}  // namespace rowsim
