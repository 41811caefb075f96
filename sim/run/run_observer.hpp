#pragma once
// Something that watches a run step by step (a video recorder) and writes
// its own files. It reads the simulation and never changes it, so a run with
// observers gives the same results as one without.

#include <string>

namespace rowsim::run {

class Simulation;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void afterStep(const Simulation& sim) = 0;
  virtual void finish(const Simulation& sim) = 0;
  // A few words for the progress line ("frame 120"), or nothing.
  virtual std::string progressNote() const { return {}; }
};

}  // namespace rowsim::run
