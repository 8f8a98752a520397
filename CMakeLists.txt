# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
# 3.16.3 is the minimum 4.x declares (older distributions need newer Boost and
# nlohmann-json than they ship, too); the policies are 3.25's wherever that is
# available (it is what the project is tested with).
cmake_minimum_required(VERSION 3.16.3...3.25)
project(behaviortree_cpp VERSION 4.10.0 LANGUAGES CXX
        DESCRIPTION "Canopy: a drop-in BehaviorTree.CPP 4.x engine")

# PROJECT_IS_TOP_LEVEL needs CMake 3.21.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_btcpp_top_level ON)
else()
  set(_btcpp_top_level OFF)
endif()

option(BTCPP_SHARED_LIBS "Build behaviortree_cpp as a shared library" ON)
option(BTCPP_BUILD_TESTS "Build the test suite" ${_btcpp_top_level})
option(BTCPP_BUILD_EXAMPLES "Build the examples" ${_btcpp_top_level})
# 4.x's names for these two, which packaging recipes and Dockerfiles pass.
# Taken once and then dropped, so a later -DBTCPP_BUILD_TESTS=... still counts.
if(DEFINED BTCPP_UNIT_TESTS)
  set(BTCPP_BUILD_TESTS ${BTCPP_UNIT_TESTS} CACHE BOOL "Build the test suite" FORCE)
  unset(BTCPP_UNIT_TESTS CACHE)
  unset(BTCPP_UNIT_TESTS)
endif()
if(DEFINED BTCPP_EXAMPLES)
  set(BTCPP_BUILD_EXAMPLES ${BTCPP_EXAMPLES} CACHE BOOL "Build the examples" FORCE)
  unset(BTCPP_EXAMPLES CACHE)
  unset(BTCPP_EXAMPLES)
endif()
# CTest's standard switch, which colcon, ament and distribution packaging
# pass: BUILD_TESTING=OFF turns the test suite off (and with it the need for
# GoogleTest). Read only at the top level: a parent's include(CTest) sets it
# ON for its own tests, which must not turn ours on.
if(_btcpp_top_level AND DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
  if(BTCPP_BUILD_TESTS)
    message(STATUS "BUILD_TESTING is OFF: the test suite is not built (BTCPP_BUILD_TESTS ignored)")
  endif()
  set(BTCPP_BUILD_TESTS OFF)
endif()
option(BTCPP_BUILD_TOOLS "Build bt4_nodes_model, bt4_plugin_manifest and canopy" ${_btcpp_top_level})
option(BTCPP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(BTCPP_BUILD_BENCHMARKS "Build the benchmark suite in bench/ (needs libbenchmark-dev)" OFF)
# On also in a parent project, as 4.x installs unconditionally: a parent that
# exports its own targets linking BT::behaviortree_cpp needs ours exported.
option(BTCPP_INSTALL "Install headers, library and package config" ON)
# Off by default, so that a newer compiler's new warning does not break a
# user's build; the project's own test command turns it on.
option(BTCPP_WERROR "Treat compiler warnings as errors" OFF)
option(BTCPP_SQLITE_LOGGING "Build SqliteLogger (needs libsqlite3-dev)" ON)
option(BTCPP_GROOT_INTERFACE "Build Groot2Publisher (needs libzmq3-dev, cppzmq-dev)" ON)
set(BTCPP_SANITIZE "" CACHE STRING "Sanitizers for our targets: address;undefined or thread")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# MODULE: Debian also ships an expat-config.cmake (target expat::expat), which
# CMAKE_FIND_PACKAGE_PREFER_CONFIG would pick instead of EXPAT::EXPAT.
find_package(EXPAT MODULE REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS context)
find_package(Threads REQUIRED)
if(BTCPP_SQLITE_LOGGING)
  find_package(SQLite3 REQUIRED)
endif()
if(BTCPP_GROOT_INTERFACE)
  find_package(cppzmq REQUIRED)
endif()

# Warnings and sanitizers apply to our own targets only (no global flags).
add_library(btcpp_build_flags INTERFACE)
target_compile_features(btcpp_build_flags INTERFACE cxx_std_17)
target_compile_options(btcpp_build_flags INTERFACE -Wall -Wextra)
if(BTCPP_WERROR)
  target_compile_options(btcpp_build_flags INTERFACE -Werror)
endif()
if(BTCPP_BUILD_FUZZERS)
  # Coverage instrumentation of the library for libFuzzer (clang only).
  target_compile_options(btcpp_build_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(BTCPP_SANITIZE)
  # "undefined" leaves out float-cast-overflow in GCC and clang: a double
  # beyond an integer's range cast to it (a JSON number, a script result) is
  # undefined behaviour we want reported too.
  string(REPLACE "," ";" _btcpp_sanitize_list "${BTCPP_SANITIZE}")  # both spellings
  if("undefined" IN_LIST _btcpp_sanitize_list)
    list(APPEND _btcpp_sanitize_list float-cast-overflow)
  endif()
  string(REPLACE ";" "," _btcpp_sanitizers "${_btcpp_sanitize_list}")
  target_compile_options(btcpp_build_flags INTERFACE
    -fsanitize=${_btcpp_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(btcpp_build_flags INTERFACE -fsanitize=${_btcpp_sanitizers})
endif()

set(BTCPP_SOURCES
  # util
  src/util/clock.cpp
  src/util/demangle.cpp
  src/util/entry_mutex.cpp
  src/util/fast_clock.cpp
  src/util/interned_names.cpp
  src/util/read_file.cpp
  src/util/strings.cpp
  src/util/tick_time.cpp
  src/util/timer_service.cpp
  src/util/wildcards.cpp
  # types
  src/types/blackboard.cpp
  src/types/json_hooks.cpp
  src/types/numeric_safety.cpp
  src/types/polymorphic_cast_registry.cpp
  src/types/safe_any.cpp
  src/types/string_conversion.cpp
  src/types/type_info.cpp
  # script
  src/script/compiler.cpp
  src/script/evaluator.cpp
  src/script/fast_evaluator.cpp
  src/script/fast_lowering.cpp
  src/script/parser.cpp
  src/script/script_api.cpp
  src/script/tokenizer.cpp
  src/script/value_ops.cpp
  # node
  src/node/action_node.cpp
  src/node/condition_node.cpp
  src/node/control_node.cpp
  src/node/coro_action.cpp
  src/node/decorator_node.cpp
  src/node/execute_tick.cpp
  src/node/node_scripts.cpp
  src/node/port_access.cpp
  src/node/threaded_action.cpp
  src/node/tree_context.cpp
  src/node/observer_list.cpp
  src/node/status_observers.cpp
  src/node/instantiation.cpp
  src/node/transition_batch.cpp
  src/node/tree_node.cpp
  src/node/node_config.cpp
  # nodes
  src/nodes/child_status.cpp
  src/nodes/actions/blackboard_actions.cpp
  src/nodes/actions/script_nodes.cpp
  src/nodes/actions/sleep_node.cpp
  src/nodes/actions/test_node.cpp
  src/nodes/controls/fallback_node.cpp
  src/nodes/controls/if_then_else_node.cpp
  src/nodes/controls/parallel_all_node.cpp
  src/nodes/controls/parallel_node.cpp
  src/nodes/controls/reactive_fallback.cpp
  src/nodes/controls/reactive_sequence.cpp
  src/nodes/controls/sequence_node.cpp
  src/nodes/controls/sequence_with_memory_node.cpp
  src/nodes/controls/switch_node.cpp
  src/nodes/controls/try_catch_node.cpp
  src/nodes/controls/while_do_else_node.cpp
  src/nodes/decorators/delay_node.cpp
  src/nodes/decorators/entry_updated.cpp
  src/nodes/decorators/loop_queue.cpp
  src/nodes/decorators/precondition_node.cpp
  src/nodes/decorators/repeat_retry.cpp
  src/nodes/decorators/run_once_subtree.cpp
  src/nodes/decorators/simple_decorators.cpp
  src/nodes/decorators/timeout_node.cpp
  # tree
  src/tree/tree.cpp
  src/tree/visitors.cpp
  # xml
  src/xml/attribute_typos.cpp
  src/xml/builtin_checks.cpp
  src/xml/document_loader.cpp
  src/xml/document_encoding.cpp
  src/xml/lenient_markup.cpp
  src/xml/tree_builder.cpp
  src/xml/verify.cpp
  src/xml/xml_dom.cpp
  src/xml/xml_fast_scan.cpp
  src/xml/xml_location.cpp
  src/xml/xml_names.cpp
  src/xml/xml_parser.cpp
  src/xml/xml_printer.cpp
  src/xml/xml_writers.cpp
  src/xml/xsd_writer.cpp
  # loggers
  src/loggers/abstract_logger.cpp
  src/loggers/btlog_format.cpp
  src/loggers/cout_logger.cpp
  src/loggers/file_logger2.cpp
  src/loggers/log_file.cpp
  src/loggers/minitrace_logger.cpp
  src/loggers/tree_observer.cpp
  # json
  src/json/json_export.cpp
  src/json/json_support.cpp
  # factory
  src/factory/bt_factory.cpp
  src/factory/builtin_nodes.cpp
  src/factory/library_file_check.cpp
  src/factory/plugins.cpp
  src/factory/shared_library.cpp
  src/factory/substitution.cpp
  src/factory/substitution_json.cpp
)

if(BTCPP_SQLITE_LOGGING)
  list(APPEND BTCPP_SOURCES src/loggers/sqlite_logger.cpp)
endif()
if(BTCPP_GROOT_INTERFACE)
  list(APPEND BTCPP_SOURCES
    src/groot2/groot2_protocol.cpp
    src/groot2/groot2_publisher.cpp
    src/groot2/hook_registry.cpp
    src/groot2/blackboard_dump.cpp)
endif()

if(BTCPP_SHARED_LIBS)
  add_library(behaviortree_cpp SHARED ${BTCPP_SOURCES})
else()
  add_library(behaviortree_cpp STATIC ${BTCPP_SOURCES})
endif()
add_library(BT::behaviortree_cpp ALIAS behaviortree_cpp)
set_target_properties(behaviortree_cpp PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME behaviortree_cpp)
target_include_directories(behaviortree_cpp
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(behaviortree_cpp PUBLIC cxx_std_17)
# Calls between the library's own functions bind locally: inlining across
# them is allowed within a file (-fno-semantic-interposition), and calls from
# one file to another skip the PLT (-Bsymbolic-functions: one jump and one
# GOT load fewer per call). Nobody interposes Canopy's internals.
target_compile_options(behaviortree_cpp PRIVATE -fno-semantic-interposition)
if(BTCPP_SHARED_LIBS)
  target_link_options(behaviortree_cpp PRIVATE -Wl,-Bsymbolic-functions)
endif()
target_link_libraries(behaviortree_cpp
  PUBLIC Threads::Threads ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json
  PRIVATE EXPAT::EXPAT tinyxml2::tinyxml2 Boost::context
          $<BUILD_INTERFACE:btcpp_build_flags>)
if(BTCPP_SQLITE_LOGGING)
  target_link_libraries(behaviortree_cpp PRIVATE SQLite::SQLite3)
endif()
if(BTCPP_GROOT_INTERFACE)
  target_link_libraries(behaviortree_cpp PRIVATE cppzmq)
endif()

if(BTCPP_BUILD_TESTS OR BTCPP_BUILD_EXAMPLES OR BTCPP_BUILD_BENCHMARKS)
  enable_testing()
endif()
if(BTCPP_BUILD_TOOLS)
  add_subdirectory(tools/cli)
endif()
if(BTCPP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BTCPP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(BTCPP_BUILD_FUZZERS OR BTCPP_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(BTCPP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(BTCPP_INSTALL)
  install(TARGETS behaviortree_cpp EXPORT behaviortree_cppTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Headers of the optional parts are installed only with their implementation.
  set(_btcpp_header_excludes)
  if(NOT BTCPP_SQLITE_LOGGING)
    list(APPEND _btcpp_header_excludes PATTERN bt_sqlite_logger.h EXCLUDE)
  endif()
  if(NOT BTCPP_GROOT_INTERFACE)
    list(APPEND _btcpp_header_excludes
      PATTERN groot2_publisher.h EXCLUDE PATTERN groot2_protocol.h EXCLUDE)
  endif()
  install(DIRECTORY include/behaviortree_cpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          ${_btcpp_header_excludes})
  install(EXPORT behaviortree_cppTargets
    NAMESPACE BT::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/behaviortree_cpp)
  configure_package_config_file(cmake/behaviortree_cppConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/behaviortree_cppConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/behaviortree_cpp)
  write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/behaviortree_cppConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/behaviortree_cppConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/behaviortree_cppConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/behaviortree_cpp)
endif()
