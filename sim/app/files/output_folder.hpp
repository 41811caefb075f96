#pragma once
// A run's output folder appears whole or not at all, and rowsim only ever
// removes or replaces what it proves it made itself.
//
// Files are written into a hidden staging folder beside the target
// (`.NAME.partial-HOST.PID`) that holds a proof file (`.rowsim-staging.json`:
// its own name, host and process) from the moment it is created. commit()
// writes the marker file `.rowsim-output.json` (what made the folder and
// every file in it) last, then swaps the staging folder and the target in
// one atomic rename, so at every instant the target holds either the older
// complete output or the new one. A target that exists is replaced only
// when it is a folder (not a symbolic link) holding a marker and nothing the
// marker does not list; anything else is refused with an InputError before
// the run starts. A staging folder left by a process that no longer lives
// on this host (killed, or a power cut) never looks complete, and the next
// OutputFolder for the same target removes it, but only when its proof
// names that very folder: a folder merely named like one is never touched.
// Parent folders the constructor created are removed again when the run
// fails before its commit.
//
// A folder whose work goes on elsewhere (a sweep's cases on a cluster) is
// committed open: its marker names folders ("cases/") that rowsim's tasks
// fill later and the names of what those tasks put there. Anything else
// found in an open folder is a stranger: it makes the folder not
// replaceable, and seal() (which lists what the tasks wrote once it is all
// there) leaves it out of the marker and reports it.

#include <filesystem>
#include <string>
#include <vector>

namespace rowsim::app {

// A folder inside an output folder that rowsim's own tasks fill after the
// commit, and the names (ECMAScript regular expressions, matched whole
// against the first path component below the folder) of what they put there.
// A staging folder with its proof is accepted in any open folder.
struct OpenFolder {
  std::string name;                  // relative, with a trailing '/' ("cases/")
  std::vector<std::string> outputs;  // rowsim output folders, each checked by its own marker
  std::vector<std::string> files;    // plain files (a task's log, a result)
};

class OutputFolder {
 public:
  // `kind` says what writes the folder ("run", "sweep", "validate"); it is
  // recorded in the marker. Throws InputError when the target may not be
  // replaced, naming the path and why.
  OutputFolder(const std::filesystem::path& target, const std::string& kind);
  ~OutputFolder();  // removes the staging folder (and parents it made) unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Writes the marker and moves the staging folder into place, replacing an
  // older rowsim output folder atomically. `open`: the folders in it that
  // rowsim's own tasks add to after the commit.
  void commit(const std::vector<OpenFolder>& open = {});

  // A committed folder's marker rewritten to list what it holds now and to
  // have no open folders (sealed). `added`: what the caller (rowsim) has
  // just put into the folder (relative paths; a folder with all it holds).
  // Returns the strangers found (relative paths), which the marker does not
  // list.
  static std::vector<std::string> seal(const std::filesystem::path& folder,
                                       const std::vector<std::string>& added = {});
  // A committed folder's marker given the open folders `open` again.
  static void reopen(const std::filesystem::path& folder, const std::vector<OpenFolder>& open);

  // The marker's file name inside a complete output folder.
  static const char* markerName() { return ".rowsim-output.json"; }
  // The proof file's name inside a staging folder.
  static const char* stagingProofName() { return ".rowsim-staging.json"; }
  // Makes `folder` (which must exist) provably rowsim's scratch: a proof
  // naming it, this host and this process.
  static void writeStagingProof(const std::filesystem::path& folder);
  // True when `folder` is a complete rowsim output folder.
  static bool isComplete(const std::filesystem::path& folder);
  // Removes the staging folders beside `target` whose proof shows they
  // belong to processes of this host that no longer run; an older output
  // moved aside by such a process is put back when the target is missing.
  static void removeStalePartials(const std::filesystem::path& target);

 private:
  void removeCreatedParents() noexcept;

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> created_parents_;  // deepest first
  std::string kind_;
  bool committed_ = false;
};

}  // namespace rowsim::app
