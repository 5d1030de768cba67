# Fails when a file tracked in git points at something outside the repository (the design
# notes, the robot-fact notes, a sibling `shared` folder) or names a tracker item by number,
# and when docs/ or README.md hold work-diary material (session numbers, scratch paths).
# The patterns are assembled from pieces so that this file does not match itself.
# Run: cmake -DSOURCE_DIR=<repo> -P check_self_contained.cmake   (prints SKIPPED without git)
cmake_minimum_required(VERSION 3.16)

# Files owned by work in progress elsewhere that still hold such references; their hits are
# reported but do not fail the test. Empty this list when that work has been merged.
set(PENDING_ELSEWHERE)

find_program(GIT git)
if(NOT GIT)
  message("SKIPPED: git not found")
  return()
endif()
execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --is-inside-work-tree
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message("SKIPPED: ${SOURCE_DIR} is not a git work tree")
  return()
endif()

string(CONCAT pat_outside
  "DES" "IGN\\.md|FA" "CTS\\.md|\\.\\./sha" "red|shared/tr" "on1|[Ii]ss" "ue #?[0-9]+")
string(CONCAT pat_diary "[Ss]ess" "ion [0-9]+|steal jif" "fies|/t" "mp/")
set(self "tests/repo/check_self_contained.cmake")

# git grep over the tracked files: exit 0 = hits, 1 = none, anything else = error. The hits are
# kept as text (git grep output in CMake lists would split at `;` and `[`).
function(scan pattern out)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} grep -n -I -E "${pattern}" -- ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE hits ERROR_VARIABLE err)
  if(rc GREATER 1)
    message(FATAL_ERROR "git grep failed (${rc}): ${err}")
  endif()
  set(${out} "${hits}" PARENT_SCOPE)
endfunction()

set(excludes ":(exclude)${self}")
foreach(f IN LISTS PENDING_ELSEWHERE)
  list(APPEND excludes ":(exclude)${f}")
endforeach()
scan("${pat_outside}" outside . ${excludes})
scan("${pat_diary}" diary docs README.md ${excludes})
if(PENDING_ELSEWHERE)
  scan("${pat_outside}" pending_outside ${PENDING_ELSEWHERE})
  scan("${pat_diary}" pending_diary ${PENDING_ELSEWHERE})
  if(NOT "${pending_outside}${pending_diary}" STREQUAL "")
    message("Pending in files owned by work elsewhere (not failing):\n"
            "${pending_outside}${pending_diary}")
  endif()
endif()
if(NOT "${outside}${diary}" STREQUAL "")
  message("${outside}${diary}")  # verbatim (FATAL_ERROR would re-wrap the lines)
  message(FATAL_ERROR "the lines above point outside the repository, name a tracker number or "
                      "hold diary notes: write the fact into docs/ and point there")
endif()
message("No references outside the repository.")
