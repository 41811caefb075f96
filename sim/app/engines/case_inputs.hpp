#pragma once
// What a study reads once for all its cases before it forks them: each
// case's scenario file and the robot models it names. A forked case starts
// with them in memory (loadScenario and loadRobotDescription keep what this
// process read while the files are unchanged), as the issue's "models once
// per study" asks; an exec'd case reads them itself.

#include <vector>

#include "sim/app/engines/case_runner.hpp"

namespace rowsim::app {

// Reads each distinct scenario file of `cases` (with its origin) and the
// tractor's and the implement's URDFs it names. A file that does not read
// is left alone: its cases meet the error themselves, as they would have.
void readCaseInputs(const std::vector<Case>& cases);

}  // namespace rowsim::app
