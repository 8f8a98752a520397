# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Numbered tutorials. Each one is also a test: it must run and exit 0.
set(CANOPY_EXAMPLE_PROGRAMS
  t01_first_tree
  t02_basic_ports
  t03_generic_ports
  t04_reactive_sequence
  t05_crossdoor
  t06_subtree_port_remapping
)
foreach(example ${CANOPY_EXAMPLE_PROGRAMS})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE BT::behaviortree_cpp btcpp_build_flags)
  target_compile_definitions(${example} PRIVATE
    CANOPY_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME example_${example} COMMAND ${example})
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 60)
endforeach()
