# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The command-line tools (docs/tools.md): bt4_nodes_model and
# bt4_plugin_manifest as in BehaviorTree.CPP 4.10, and `canopy`.

# The commands, shared by the three executables.
add_library(canopy_cli_commands STATIC
  cli_helpers.cpp
  nodes_model.cpp
  replay.cpp
  validate.cpp
  xml_scan.cpp
  xsd.cpp)
target_include_directories(canopy_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(canopy_cli_commands
  PUBLIC BT::behaviortree_cpp
  PRIVATE btcpp_build_flags)

add_executable(bt4_nodes_model bt4_nodes_model.cpp)
add_executable(bt4_plugin_manifest bt4_plugin_manifest.cpp)
add_executable(canopy main.cpp)
target_compile_definitions(canopy PRIVATE CANOPY_VERSION="${PROJECT_VERSION}")

set(_btcpp_tools bt4_nodes_model bt4_plugin_manifest canopy)
foreach(tool ${_btcpp_tools})
  target_link_libraries(${tool} PRIVATE canopy_cli_commands btcpp_build_flags)
  # Installed next to lib/: find the installed library without LD_LIBRARY_PATH.
  set_target_properties(${tool} PROPERTIES
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endforeach()

if(BTCPP_INSTALL)
  # OPTIONAL: builds of selected targets only (tests/consumers) install the
  # library without the tools.
  install(TARGETS ${_btcpp_tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
endif()
