#pragma once
// A run whose controller is a plugin rowsim did not build runs in a forked
// child that this process watches. A plugin in rowsim's own process can end
// it in ways no handler sees (`_exit(0)`, a crash in its destructor); the
// child tells this process through a pipe when its output folder is
// committed and with what code it ends, so that whatever else ends it is
// exit 2 with a message naming the controller, and a crash after the
// results were complete keeps them (exit 0 or 1, as the run decided).

#include <filesystem>
#include <functional>
#include <string>

namespace rowsim::app {

// Runs `body` (the whole run: it returns its exit code) in a watched child.
// `controller` names the plugin for messages; `out` is the run's output
// folder, whose staging folder is cleared when the child dies before its
// commit. Signals this process receives (SIGINT, SIGTERM, SIGHUP) are
// passed on to the child.
int runWatched(const std::string& controller, const std::filesystem::path& out,
               const std::function<int()>& body);

// Called by the run once its output folder is committed, with the exit
// code it will end with (0, or 1 for failed expectations); a no-op outside
// a watched child.
void reportCommitted(int exit_code);

}  // namespace rowsim::app
