#pragma once
// A run's output folder appears whole or not at all, and rowsim only ever
// replaces a folder that it made itself.
//
// Files are written into a hidden staging folder beside the target
// (`.NAME.partial-HOST.PID`). commit() writes the marker file
// `.rowsim-output.json` (what made the folder and every file in it) last,
// then swaps the staging folder and the target in one atomic rename, so at
// every instant the target holds either the older complete output or the
// new one. A target that exists is replaced only when it is a folder (not a
// symbolic link) holding a marker and nothing the marker does not list;
// anything else is refused with an InputError before the run starts. A
// staging folder left by a process that no longer lives on this host
// (killed, or a power cut) never looks complete, and the next OutputFolder
// for the same target removes it.
//
// A folder whose work goes on elsewhere (a sweep's cases on a cluster) is
// committed open: its marker names folders ("cases/") that rowsim's tasks
// fill later, and seal() lists what they wrote once it is all there.

#include <filesystem>
#include <string>
#include <vector>

namespace rowsim::app {

class OutputFolder {
 public:
  // `kind` says what writes the folder ("run", "sweep", "validate"); it is
  // recorded in the marker. Throws InputError when the target may not be
  // replaced, naming the path and why.
  OutputFolder(const std::filesystem::path& target, const std::string& kind);
  ~OutputFolder();  // removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Writes the marker and moves the staging folder into place, replacing an
  // older rowsim output folder atomically. `open_entries` ("cases/"): the
  // folders in it that rowsim's own tasks add to after the commit.
  void commit(const std::vector<std::string>& open_entries = {});

  // A committed folder's marker rewritten to list what it holds now and to
  // have no open folders (sealed), or to add `open_entries` (reopened).
  static void seal(const std::filesystem::path& folder);
  static void reopen(const std::filesystem::path& folder,
                     const std::vector<std::string>& open_entries);

  // The marker's file name inside a complete output folder.
  static const char* markerName() { return ".rowsim-output.json"; }
  // True when `folder` is a complete rowsim output folder.
  static bool isComplete(const std::filesystem::path& folder);
  // Removes the staging folders beside `target` that belong to processes of
  // this host that no longer run.
  static void removeStalePartials(const std::filesystem::path& target);

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::string kind_;
  bool committed_ = false;
};

}  // namespace rowsim::app
