#pragma once
// `rowsim validate [--out DIR] [-j N | --engine slurm ...] [--seeds K] [--no-beyond]`: every
// experiment of the thesis that rowsim reproduces, each over K seeds, set
// side by side with the thesis's figures and their bands. Writes
// DIR/validation.md (the table), DIR/validation.json and DIR/plots/; exit 1
// when any band fails, 2 on an error.

#include "sim/app/studies/validation_study.hpp"

namespace CLI {
class App;
}

namespace rowsim::app {

// The command's options are the study's parameters.
using ValidateRequest = ValidationRun;

void addValidateCommand(CLI::App& app, ValidateRequest& request);
int validateCommand(const ValidateRequest& request);

}  // namespace rowsim::app
