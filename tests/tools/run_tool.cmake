# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Runs one command-line tool and checks what it did:
#   cmake -DTOOL=<exe> [-DARGS=a|b|c] [-DRC=<exit code>] [-DSTDOUT_FILE=<file>]
#         [-DSTDOUT_HAS=s1|s2] [-DSTDOUT_LACKS=s1|s2] [-DSTDERR_HAS=s1|s2]
#         [-DSTDERR_EMPTY=ON] [-DSTDOUT_TO=<file>] [-DENV=NAME=value] -P run_tool.cmake
# STDOUT_TO sends stdout to a file instead (/dev/full: a write that fails).
# ENV sets one environment variable for the tool.
# ARGS and the *_HAS / *_LACKS lists are separated by '|' (ctest would split
# ';'). STDOUT_FILE must equal stdout byte for byte; *_HAS and *_LACKS are
# literal substrings. A sanitizer report on stderr always fails the check,
# so "exit 1" can never be a crash that ASan turned into exit code 1.
if(NOT DEFINED RC)
  set(RC 0)
endif()
set(arguments "")
if(DEFINED ARGS AND NOT ARGS STREQUAL "")
  string(REPLACE "|" ";" arguments "${ARGS}")
endif()
set(launcher "")
if(DEFINED ENV)
  set(launcher ${CMAKE_COMMAND} -E env ${ENV})
endif()
if(DEFINED STDOUT_TO)
  execute_process(COMMAND ${launcher} ${TOOL} ${arguments}
    RESULT_VARIABLE rc OUTPUT_FILE ${STDOUT_TO} ERROR_VARIABLE err)
  set(out "")
else()
  execute_process(COMMAND ${launcher} ${TOOL} ${arguments}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()

set(problems "")
if(NOT rc STREQUAL "${RC}")
  string(APPEND problems "exit code ${rc}, expected ${RC}\n")
endif()
if(err MATCHES "Sanitizer|runtime error:|terminate called")
  string(APPEND problems "crash report on stderr\n")
endif()
if(DEFINED STDOUT_FILE)
  file(READ ${STDOUT_FILE} expected)
  if(NOT out STREQUAL expected)
    string(APPEND problems "stdout differs from ${STDOUT_FILE}\n")
  endif()
endif()

# Appends to `problems` for each '|'-separated needle of `needles` that is
# (FOUND=OFF) or is not (FOUND=ON) in `haystack`.
function(check_substrings label haystack needles found)
  string(REPLACE "|" ";" needles "${needles}")
  foreach(needle IN LISTS needles)
    string(FIND "${haystack}" "${needle}" position)
    if(found AND position EQUAL -1)
      string(APPEND problems "${label} lacks: ${needle}\n")
    elseif(NOT found AND NOT position EQUAL -1)
      string(APPEND problems "${label} contains: ${needle}\n")
    endif()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

if(DEFINED STDOUT_HAS)
  check_substrings(stdout "${out}" "${STDOUT_HAS}" ON)
endif()
if(DEFINED STDOUT_LACKS)
  check_substrings(stdout "${out}" "${STDOUT_LACKS}" OFF)
endif()
if(DEFINED STDERR_HAS)
  check_substrings(stderr "${err}" "${STDERR_HAS}" ON)
endif()
if(STDERR_EMPTY AND NOT err STREQUAL "")
  string(APPEND problems "stderr is not empty\n")
endif()

if(NOT problems STREQUAL "")
  message(FATAL_ERROR "${TOOL} ${arguments}\n${problems}"
                      "--- stdout:\n${out}\n--- stderr:\n${err}")
endif()
