# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# cmake -DCOMPILER=... -DINCLUDE_DIR=... -DSOURCE=... -P run_compile_fail.cmake
# The source must NOT compile, and the compiler output must contain the text
# of its first-line "// EXPECT: <text>" comment.
file(STRINGS ${SOURCE} first_line LIMIT_COUNT 1)
string(REGEX REPLACE "^// EXPECT: " "" expected "${first_line}")
execute_process(COMMAND ${COMPILER} -std=c++17 -fsyntax-only -I${INCLUDE_DIR} ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must not")
endif()
string(FIND "${out}${err}" "${expected}" position)
if(position EQUAL -1)
  message(FATAL_ERROR "${SOURCE} failed to compile without the expected message '${expected}':\n${err}")
endif()
