# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Fuzz targets. With BTCPP_BUILD_FUZZERS=ON and clang they are linked with
# libFuzzer (see docs/fuzzing.md); otherwise they are built with a small
# standalone driver and the test suite runs a short smoke pass.
set(BTCPP_FUZZ_TARGETS script_fuzzer xml_fuzzer xml_scan_fuzzer json_fuzzer)

foreach(target ${BTCPP_FUZZ_TARGETS})
  if(BTCPP_BUILD_FUZZERS)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp standalone_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE BT::behaviortree_cpp btcpp_build_flags)
endforeach()
# The differential target calls the XML reader's testing hook.
target_include_directories(xml_scan_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# .btlog reading and `canopy replay`: needs the tools' command library.
if(TARGET canopy_cli_commands)
  if(BTCPP_BUILD_FUZZERS)
    add_executable(btlog_fuzzer btlog_fuzzer.cpp)
    target_compile_options(btlog_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(btlog_fuzzer PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(btlog_fuzzer btlog_fuzzer.cpp standalone_main.cpp)
  endif()
  target_link_libraries(btlog_fuzzer PRIVATE canopy_cli_commands btcpp_build_flags)
endif()

if(NOT BTCPP_BUILD_FUZZERS AND BTCPP_BUILD_TESTS)
  file(GLOB script_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/script/*)
  file(GLOB xml_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/xml/*)
  file(GLOB json_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/json/*)
  add_test(NAME fuzz_smoke_script COMMAND script_fuzzer ${script_seeds} --mutations 20000)
  add_test(NAME fuzz_smoke_xml COMMAND xml_fuzzer ${xml_seeds} --mutations 3000)
  add_test(NAME fuzz_smoke_xml_scan COMMAND xml_scan_fuzzer ${xml_seeds} --mutations 20000)
  add_test(NAME fuzz_smoke_json COMMAND json_fuzzer ${json_seeds} --mutations 20000)
  set_tests_properties(fuzz_smoke_script fuzz_smoke_xml fuzz_smoke_xml_scan fuzz_smoke_json
                       PROPERTIES TIMEOUT 300)
  if(TARGET btlog_fuzzer)
    file(GLOB btlog_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/btlog/*)
    add_test(NAME fuzz_smoke_btlog COMMAND btlog_fuzzer ${btlog_seeds} --mutations 3000)
    set_tests_properties(fuzz_smoke_btlog PROPERTIES TIMEOUT 300)
  endif()
endif()
