# Writes OUT, the header of the version rowsim reports: PROJECT_VERSION,
# with `git describe --always --dirty` of SOURCE_DIR after a '+' where the
# source is a clone. Run at every build (sim/app/CMakeLists.txt), so the
# version names the commit built, not the one configured; the header is
# rewritten only when the version changed, so only then is anything
# compiled again.
set(version "${PROJECT_VERSION}")
if(GIT_EXECUTABLE)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" describe --always --dirty
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE described_status ERROR_QUIET)
  if(described_status EQUAL 0 AND described)
    set(version "${PROJECT_VERSION}+${described}")
  endif()
endif()
set(text "#pragma once\n// Generated at build time by sim/app/files/version_header.cmake.\n#define ROWSIM_VERSION \"${version}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
