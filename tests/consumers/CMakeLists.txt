# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Installs the library into a temporary prefix, then configures, builds and
# runs a small user project that finds it with find_package().
set(_btcpp_consumer_flags "")
if(BTCPP_SANITIZE)
  string(REPLACE ";" "," _san "${BTCPP_SANITIZE}")
  set(_btcpp_consumer_flags "-fsanitize=${_san}")
endif()
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_package
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package_work
    -DEXTRA_FLAGS=${_btcpp_consumer_flags}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)

# The core builds without ZeroMQ and SQLite (their CMake options off).
add_test(NAME minimal_build_without_optional_deps
  COMMAND ${CMAKE_COMMAND}
    -DPROJECT_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/minimal_work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_minimal_build.cmake)
set_tests_properties(minimal_build_without_optional_deps PROPERTIES TIMEOUT 900)
