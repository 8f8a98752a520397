# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The core library builds and installs without the optional dependencies:
#   cmake -DPROJECT_DIR=... -DWORK_DIR=... -P run_minimal_build.cmake
# Configures Canopy with BTCPP_GROOT_INTERFACE and BTCPP_SQLITE_LOGGING off
# (and config packages preferred),
# builds the library and the first tutorial, runs it, and checks that the
# library does not link ZeroMQ or SQLite and that their headers are not installed.
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${WORK_DIR}/build -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Debug -DBTCPP_GROOT_INTERFACE=OFF -DBTCPP_SQLITE_LOGGING=OFF
    -DBTCPP_BUILD_TESTS=OFF -DBTCPP_BUILD_EXAMPLES=ON
    # Config packages first (vcpkg/conan-style setups): Debian's
    # expat-config.cmake must not replace FindEXPAT's EXPAT::EXPAT.
    -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build --target t01_first_tree -j2)
run(${WORK_DIR}/build/examples/t01_first_tree)
if(NOT last_output MATCHES "SUCCESS")
  message(FATAL_ERROR "unexpected t01 output: ${last_output}")
endif()
file(GLOB library ${WORK_DIR}/build/libbehaviortree_cpp.so.*.*)
run(ldd ${library})
if(last_output MATCHES "libzmq|libsqlite3")
  message(FATAL_ERROR "the minimal library links an optional dependency:\n${last_output}")
endif()
run(${CMAKE_COMMAND} --install ${WORK_DIR}/build --prefix ${WORK_DIR}/prefix)
foreach(header groot2_publisher.h groot2_protocol.h bt_sqlite_logger.h)
  if(EXISTS ${WORK_DIR}/prefix/include/behaviortree_cpp/loggers/${header})
    message(FATAL_ERROR "${header} is installed without its implementation")
  endif()
endforeach()
message(STATUS "minimal build ok")
