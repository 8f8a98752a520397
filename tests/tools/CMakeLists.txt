# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# The command-line tools (docs/tools.md), run as a user runs them. Each test
# is one process checked by run_tool.cmake: exit code, exact stdout or
# substrings of stdout/stderr, and no sanitizer report.
if(NOT BTCPP_BUILD_TOOLS)
  return()
endif()

set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_logs ${CMAKE_CURRENT_BINARY_DIR}/logs)
set(_plugin $<TARGET_FILE:canopy_test_plugin>)
set(_no_symbol_plugin $<TARGET_FILE:canopy_no_symbol_plugin>)
set(_throwing_plugin $<TARGET_FILE:canopy_throwing_plugin>)

# canopy_tool_test(<name> TOOL <target> [ARGS ...] [RC <code>] [STDOUT_FILE <file>]
#                  [STDOUT_HAS ...] [STDOUT_LACKS ...] [STDERR_HAS ...]
#                  [STDERR_EMPTY] [NEEDS_LOGS] [STDOUT_TO <file>] [ENV NAME=value])
function(canopy_tool_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "STDERR_EMPTY;NEEDS_LOGS" "TOOL;RC;STDOUT_FILE;STDOUT_TO;ENV"
                        "ARGS;STDOUT_HAS;STDOUT_LACKS;STDERR_HAS")
  set(defines -DTOOL=$<TARGET_FILE:${T_TOOL}>)
  foreach(key ARGS STDOUT_HAS STDOUT_LACKS STDERR_HAS)
    if(DEFINED T_${key})
      list(JOIN T_${key} "|" joined)
      list(APPEND defines "-D${key}=${joined}")
    endif()
  endforeach()
  foreach(key RC STDOUT_FILE STDOUT_TO ENV)
    if(DEFINED T_${key})
      list(APPEND defines "-D${key}=${T_${key}}")
    endif()
  endforeach()
  if(T_STDERR_EMPTY)
    list(APPEND defines -DSTDERR_EMPTY=ON)
  endif()
  add_test(NAME tools.${name}
    COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties(tools.${name} PROPERTIES TIMEOUT 30)
  if(T_NEEDS_LOGS)
    set_tests_properties(tools.${name} PROPERTIES FIXTURES_REQUIRED canopy_btlogs)
  endif()
endfunction()

#---------------------------------------------------------------- bt4_nodes_model

canopy_tool_test(Bt4NodesModel.PrintsEmptyModel_WhenNoArguments
  TOOL bt4_nodes_model STDOUT_FILE ${_data}/empty_nodes_model.txt STDERR_EMPTY)
canopy_tool_test(Bt4NodesModel.ListsBuiltins_WhenIncludeBuiltin
  TOOL bt4_nodes_model ARGS --include-builtin
  STDOUT_HAS "<Control ID=\"Sequence\"" "<Action ID=\"AlwaysSuccess\"" STDERR_EMPTY)
canopy_tool_test(Bt4NodesModel.PrintsUsage_WhenHelp
  TOOL bt4_nodes_model ARGS --help
  STDOUT_HAS "Usage: " "Options:" "--include-builtin" "--plugin <path>" "Examples:"
  STDERR_EMPTY)
canopy_tool_test(Bt4NodesModel.PrintsUsage_WhenShortHelp
  TOOL bt4_nodes_model ARGS -h STDOUT_HAS "Usage: " STDERR_EMPTY)
canopy_tool_test(Bt4NodesModel.Fails_WhenUnknownOption
  TOOL bt4_nodes_model ARGS --include-builtin --bogus RC 1
  STDERR_HAS "Error: Unknown option '--bogus'" STDOUT_HAS "Usage: "
  STDOUT_LACKS "<root")
canopy_tool_test(Bt4NodesModel.Fails_WhenPluginHasNoPath
  TOOL bt4_nodes_model ARGS --plugin RC 1
  STDERR_HAS "Error: --plugin requires a path argument")
canopy_tool_test(Bt4NodesModel.ListsPluginNodes_WhenPlugin
  TOOL bt4_nodes_model ARGS --plugin ${_plugin}
  STDOUT_HAS "<Action ID=\"PluginDrive\">" "<Condition ID=\"PluginCheck\"" "how fast"
  STDOUT_LACKS "ID=\"Sequence\"" STDERR_EMPTY)
canopy_tool_test(Bt4NodesModel.Fails_WhenPluginLacksSymbol
  TOOL bt4_nodes_model ARGS --plugin ${_no_symbol_plugin} RC 1
  STDERR_HAS "Error loading plugin '${_no_symbol_plugin}': "
             "can't find symbol [BT_RegisterNodesFromPlugin]"
  STDOUT_LACKS "<root")
canopy_tool_test(Bt4NodesModel.Fails_WhenPluginFileIsMissing
  TOOL bt4_nodes_model ARGS --plugin ${_data}/no_such_plugin.so RC 1
  STDERR_HAS "Error loading plugin '${_data}/no_such_plugin.so': Could not load library")
canopy_tool_test(Bt4NodesModel.Fails_WhenSamePluginLoadedTwice
  TOOL bt4_nodes_model ARGS --plugin ${_plugin} --plugin ${_plugin} RC 1
  STDERR_HAS "Error loading plugin '${_plugin}': " "already registered")
# A bare name that is a directory here is that directory: it went to the
# library search, and the error named "/lib/x86_64-linux-gnu/.".
canopy_tool_test(Bt4NodesModel.Fails_WhenPluginIsTheCurrentDirectory
  TOOL bt4_nodes_model ARGS --plugin . RC 1
  STDERR_HAS "Error loading plugin '.': Could not load library: ./.:"
  STDOUT_LACKS "<root")
# A registration that throws an int is a plugin that does not load, not abort().
canopy_tool_test(Bt4NodesModel.Fails_WhenPluginThrowsANonException
  TOOL bt4_nodes_model ARGS --plugin ${_throwing_plugin} RC 1
  ENV CANOPY_THROW_AT=registration
  STDERR_HAS "Error loading plugin '${_throwing_plugin}': unknown exception"
  STDOUT_LACKS "<root")

#---------------------------------------------------------------- bt4_plugin_manifest

# A bare file name that is not in the current directory goes to dlopen as
# given, which searches LD_LIBRARY_PATH (4.x's tools did no more than that).
canopy_tool_test(Bt4PluginManifest.FindsABareNameThroughTheLibraryPath
  TOOL bt4_plugin_manifest ARGS $<TARGET_FILE_NAME:canopy_test_plugin>
  ENV LD_LIBRARY_PATH=$<TARGET_FILE_DIR:canopy_test_plugin>
  STDOUT_FILE ${_data}/test_plugin_manifest.txt STDERR_EMPTY)

canopy_tool_test(Bt4PluginManifest.PrintsSortedIdsAndPorts_WhenPlugin
  TOOL bt4_plugin_manifest ARGS ${_plugin}
  STDOUT_FILE ${_data}/test_plugin_manifest.txt STDERR_EMPTY)
canopy_tool_test(Bt4PluginManifest.Fails_WhenNoArgument
  TOOL bt4_plugin_manifest RC 1
  STDOUT_HAS "Wrong number of command line arguments\nUsage: " " [filename]\n")
canopy_tool_test(Bt4PluginManifest.Fails_WhenTwoArguments
  TOOL bt4_plugin_manifest ARGS ${_plugin} ${_plugin} RC 1
  STDOUT_HAS "Wrong number of command line arguments")
canopy_tool_test(Bt4PluginManifest.Fails_WhenPluginLacksSymbol
  TOOL bt4_plugin_manifest ARGS ${_no_symbol_plugin} RC 1
  STDERR_HAS "Error loading plugin '${_no_symbol_plugin}': "
             "can't find symbol [BT_RegisterNodesFromPlugin]"
  STDOUT_LACKS "---------------")
canopy_tool_test(Bt4PluginManifest.Fails_WhenPluginThrowsANonException
  TOOL bt4_plugin_manifest ARGS ${_throwing_plugin} RC 1
  ENV CANOPY_THROW_AT=registration
  STDERR_HAS "Error loading plugin '${_throwing_plugin}': unknown exception"
  STDOUT_LACKS "---------------")

#---------------------------------------------------------------- canopy

canopy_tool_test(Canopy.ListsCommands_WhenHelp
  TOOL canopy ARGS --help
  STDOUT_HAS "Usage: " "validate" "replay" "nodes-model" "xsd" STDERR_EMPTY)
canopy_tool_test(Canopy.ListsCommands_WhenHelpCommand
  TOOL canopy ARGS help STDOUT_HAS "validate" "replay" STDERR_EMPTY)
canopy_tool_test(Canopy.ListsCommands_WhenHelpHelp
  TOOL canopy ARGS help help STDOUT_HAS "validate" "replay" STDERR_EMPTY)
canopy_tool_test(Canopy.Fails_WhenTheOutputCannotBeWritten
  TOOL canopy ARGS --help STDOUT_TO /dev/full RC 1
  STDERR_HAS "Error: cannot write the output")
canopy_tool_test(Bt4NodesModel.Fails_WhenTheOutputCannotBeWritten
  TOOL bt4_nodes_model ARGS --include-builtin STDOUT_TO /dev/full RC 1
  STDERR_HAS "Error: cannot write the output")
canopy_tool_test(Canopy.ListsCommands_WhenHelpDashDashHelp
  TOOL canopy ARGS help --help STDOUT_HAS "validate" "replay" STDERR_EMPTY)
canopy_tool_test(Canopy.ListsCommands_WhenHelpDashDashVersion
  TOOL canopy ARGS help --version STDOUT_HAS "validate" "--version" STDERR_EMPTY)
canopy_tool_test(Canopy.UsageListsVersionOption_WhenHelp
  TOOL canopy ARGS -h STDOUT_HAS "--version" "--help" STDERR_EMPTY)
canopy_tool_test(Canopy.Fails_WhenUnknownOption
  TOOL canopy ARGS --bogus RC 1 STDERR_HAS "Error: Unknown option '--bogus'"
  STDOUT_HAS "Usage: ")
canopy_tool_test(Canopy.PrintsCommandOptions_WhenHelpCommandWithName
  TOOL canopy ARGS help replay STDOUT_HAS "--transitions-only" STDERR_EMPTY)
canopy_tool_test(Canopy.Fails_WhenUnknownCommand
  TOOL canopy ARGS frobnicate RC 1 STDERR_HAS "Error: Unknown command 'frobnicate'")
# --version, --help and help <command> take nothing more (the rest was dropped, exit 0).
canopy_tool_test(Canopy.Fails_WhenAnArgumentFollowsVersion
  TOOL canopy ARGS --version --bogus RC 1 STDERR_HAS "Error: unexpected argument '--bogus'"
  STDOUT_LACKS "canopy 4")
canopy_tool_test(Canopy.Fails_WhenNoCommand
  TOOL canopy RC 1 STDERR_HAS "Error: missing command" STDOUT_HAS "Usage: ")
canopy_tool_test(Canopy.NodesModelMatchesBt4NodesModel_WhenNoArguments
  TOOL canopy ARGS nodes-model STDOUT_FILE ${_data}/empty_nodes_model.txt STDERR_EMPTY)
canopy_tool_test(Canopy.NodesModelFails_WhenUnknownOption
  TOOL canopy ARGS nodes-model --bogus RC 1 STDERR_HAS "Error: Unknown option '--bogus'")
canopy_tool_test(Canopy.XsdListsPluginNodes_WhenPlugin
  TOOL canopy ARGS xsd --plugin ${_plugin}
  STDOUT_HAS "<xs:schema" "PluginDrive" "</xs:schema>" STDERR_EMPTY)
canopy_tool_test(Canopy.XsdFails_WhenPluginHasNoPath
  TOOL canopy ARGS xsd --plugin RC 1 STDERR_HAS "Error: --plugin requires a path argument")

# validate
canopy_tool_test(CanopyValidate.ReportsMainTree_WhenValid
  TOOL canopy ARGS validate ${_data}/replay_tree.xml
  STDOUT_HAS "OK: ${_data}/replay_tree.xml: 6 nodes in tree 'Mission'\n" STDERR_EMPTY)
canopy_tool_test(CanopyValidate.ReportsGivenTree_WhenTreeOption
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --tree Land
  STDOUT_HAS "OK: ${_data}/replay_tree.xml: 2 nodes in tree 'Land'\n"
  STDOUT_LACKS "'Mission'" STDERR_EMPTY)
canopy_tool_test(CanopyValidate.Fails_WhenTreeOptionNamesUnknownTree
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --tree Nowhere RC 1
  STDERR_HAS "Error: " "Nowhere")
canopy_tool_test(CanopyValidate.CreatesEveryTree_WhenNoMainTree
  TOOL canopy ARGS validate ${_data}/two_trees.xml
  STDOUT_HAS "OK: ${_data}/two_trees.xml: 3 nodes in tree 'First'\n"
             "OK: ${_data}/two_trees.xml: 2 nodes in tree 'Second'\n"
  STDERR_EMPTY)
canopy_tool_test(CanopyValidate.FailsWithFileAndLine_WhenUnknownNode
  TOOL canopy ARGS validate ${_data}/invalid/unknown_node_tree.xml RC 1
  STDERR_HAS "unknown_node_tree.xml:7" "FlyToTheMoon" STDOUT_LACKS "OK:")
canopy_tool_test(CanopyValidate.FailsWithFileAndLine_WhenMalformed
  TOOL canopy ARGS validate ${_data}/invalid/malformed_tree.xml RC 1
  STDERR_HAS "malformed_tree.xml:7" STDOUT_LACKS "OK:")
canopy_tool_test(CanopyValidate.Fails_WhenFileIsMissing
  TOOL canopy ARGS validate ${_data}/no_such_tree.xml RC 1
  STDERR_HAS "Error: " "no_such_tree.xml")
canopy_tool_test(CanopyValidate.UsesPluginNodes_WhenPlugin
  TOOL canopy ARGS validate ${_data}/needs_plugins/plugin_tree.xml --plugin ${_plugin}
  STDOUT_HAS "OK: ${_data}/needs_plugins/plugin_tree.xml: 3 nodes in tree 'Drive'\n" STDERR_EMPTY)
# A bare file name is the file in the current directory (dlopen would look
# it up in the system's library path instead), as README's example has it.
canopy_tool_test(CanopyValidate.FindsAPluginByItsBareNameInTheCurrentDirectory
  TOOL canopy
  ARGS validate ${_data}/needs_plugins/plugin_tree.xml
       --plugin $<TARGET_FILE_NAME:canopy_test_plugin>
  STDOUT_HAS "OK: ${_data}/needs_plugins/plugin_tree.xml: 3 nodes in tree 'Drive'\n" STDERR_EMPTY)
set_tests_properties(tools.CanopyValidate.FindsAPluginByItsBareNameInTheCurrentDirectory
  PROPERTIES WORKING_DIRECTORY $<TARGET_FILE_DIR:canopy_test_plugin>)
canopy_tool_test(CanopyValidate.Fails_WhenPluginNodesNotLoaded
  TOOL canopy ARGS validate ${_data}/needs_plugins/plugin_tree.xml RC 1
  STDERR_HAS "plugin_tree.xml:6" "PluginCheck")
canopy_tool_test(CanopyValidate.ListsWarnings_WhenTreeHasCreationWarnings
  TOOL canopy ARGS validate ${_data}/warning_tree.xml
  STDOUT_HAS "OK: ${_data}/warning_tree.xml: 2 nodes in tree 'Main'\n"
             "warning: ${_data}/warning_tree.xml:5:" "num_cycles")
canopy_tool_test(CanopyValidate.Fails_WhenStrictAndTreeHasCreationWarnings
  TOOL canopy ARGS validate --strict ${_data}/warning_tree.xml RC 1
  STDERR_HAS "Error: ${_data}/warning_tree.xml:5:" STDOUT_LACKS "OK:")
canopy_tool_test(CanopyValidate.Fails_WhenNoFile
  TOOL canopy ARGS validate RC 1 STDERR_HAS "Error: missing the tree file")
canopy_tool_test(CanopyValidate.Fails_WhenTwoFiles
  TOOL canopy ARGS validate a.xml b.xml RC 1 STDERR_HAS "only one tree file")
canopy_tool_test(CanopyValidate.Fails_WhenTreeHasNoId
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --tree RC 1
  STDERR_HAS "Error: --tree requires an ID argument")
# A second --tree replaced the first without a word.
canopy_tool_test(CanopyValidate.Fails_WhenTreeGivenTwice
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --tree Land --tree Main RC 1
  STDERR_HAS "Error: --tree given twice ('Land' and 'Main'): one tree is validated at a time"
  STDOUT_LACKS "OK:")
# An empty argument does not survive canopy_tool_test's lists: a shell passes it.
add_test(NAME tools.CanopyValidate.Fails_WhenTreeIdIsEmpty
  COMMAND sh -c "\"$0\" validate \"$1\" --tree '' 2>&1; echo \"rc=$?\""
          $<TARGET_FILE:canopy> ${_data}/replay_tree.xml)
set_tests_properties(tools.CanopyValidate.Fails_WhenTreeIdIsEmpty PROPERTIES TIMEOUT 30
  PASS_REGULAR_EXPRESSION "^Error: --tree requires a non-empty ID\nrc=1\n$")
canopy_tool_test(CanopyValidate.NamesTheFile_WhenTheMainTreeIsMissing
  TOOL canopy ARGS validate ${_data}/invalid/missing_main_tree.xml RC 1
  STDERR_HAS "Error: ${_data}/invalid/missing_main_tree.xml:1: Can't find a tree with name: Nope")
# The message is located in the included file: no second location before it.
canopy_tool_test(CanopyValidate.NamesOnlyTheIncludedFile_WhenTheErrorIsInIt
  TOOL canopy ARGS validate ${_data}/invalid/includes_bad_tree.xml RC 1
  STDERR_HAS "Error: ${_data}/invalid/included/bad_subtree.xml:4: Node not recognized: FlyToTheMoon")
canopy_tool_test(CanopyValidate.SaysTheFileHasNoTree_WhenRootIsEmpty
  TOOL canopy ARGS validate ${_data}/invalid/no_trees.xml RC 1
  STDERR_HAS "Error: ${_data}/invalid/no_trees.xml: the file defines no <BehaviorTree>")
# A tree a plugin registered is not the file's (it was validated, and counted
# as the file's only tree).
# (Not "a tree of the file ... is taken for it": the file has none.)
canopy_tool_test(CanopyValidate.SaysTheFileHasNoTree_WhenOnlyAPluginRegisteredOne
  TOOL canopy ARGS validate ${_data}/invalid/no_trees.xml --plugin ${_plugin} RC 1
  ENV CANOPY_PLUGIN_TREE=1
  STDERR_HAS "Error: ${_data}/invalid/no_trees.xml: the file defines no <BehaviorTree> of its own (none, or only trees"
  STDOUT_LACKS "PluginTree")
# The same with --tree naming the plugin's tree (it was reported OK as the file's).
canopy_tool_test(CanopyValidate.SaysTheFileHasNoTree_WhenTreeNamesAPluginsTree
  TOOL canopy ARGS validate ${_data}/invalid/no_trees.xml --plugin ${_plugin} --tree PluginTree
  RC 1 ENV CANOPY_PLUGIN_TREE=1
  STDERR_HAS "Error: ${_data}/invalid/no_trees.xml: the file defines no <BehaviorTree>"
  STDOUT_LACKS "PluginTree")
# The file's only tree has the plugin tree's ID: it replaced that tree and is
# taken for it; "defines no <BehaviorTree>" alone denied a tree the file has.
canopy_tool_test(CanopyValidate.SaysWhy_WhenTheFilesOnlyTreeHasAPluginTreesId
  TOOL canopy ARGS validate ${_data}/invalid/only_a_plugin_trees_id.xml --plugin ${_plugin}
  RC 1 ENV CANOPY_PLUGIN_TREE=1
  STDERR_HAS "Error: ${_data}/invalid/only_a_plugin_trees_id.xml: the file defines no <BehaviorTree> of its own (none, or only trees with a plugin tree's ID, which are taken for the plugin's)"
  STDOUT_LACKS "OK:")
canopy_tool_test(CanopyValidate.Fails_WhenTreeNamesAPluginsTree
  TOOL canopy ARGS validate ${_data}/two_trees.xml --plugin ${_plugin} --tree PluginTree
  RC 1 ENV CANOPY_PLUGIN_TREE=1
  STDERR_HAS "Error: ${_data}/two_trees.xml: the tree 'PluginTree' is a plugin's, not the file's"
  STDOUT_LACKS "OK:")
# The plugin's document names its tree the main one: createTreeFromFile fell
# back on it for a file naming none, and "OK ... PluginTree" was all validate
# said (the file's trees were never created).
canopy_tool_test(CanopyValidate.CreatesTheFilesTrees_WhenAPluginsDocumentNamesAMainTree
  TOOL canopy ARGS validate ${_data}/two_trees.xml --plugin ${_plugin}
  ENV CANOPY_PLUGIN_TREE=main
  STDOUT_HAS "OK: ${_data}/two_trees.xml: 3 nodes in tree 'First'\n"
             "OK: ${_data}/two_trees.xml: 2 nodes in tree 'Second'\n"
  STDOUT_LACKS "PluginTree")
canopy_tool_test(CanopyValidate.CreatesOnlyTheFilesTrees_WhenAPluginRegisteredOne
  TOOL canopy ARGS validate ${_data}/two_trees.xml --plugin ${_plugin}
  ENV CANOPY_PLUGIN_TREE=1
  STDOUT_HAS "OK: ${_data}/two_trees.xml: 3 nodes in tree 'First'\n"
             "OK: ${_data}/two_trees.xml: 2 nodes in tree 'Second'\n"
  STDOUT_LACKS "PluginTree")
canopy_tool_test(CanopyValidate.Fails_WhenFileIsADirectory
  TOOL canopy ARGS validate ${_data}/invalid RC 1
  STDERR_HAS "Error: Cannot open the XML file '${_data}/invalid': it is a directory")
canopy_tool_test(CanopyValidate.Fails_WhenPluginLacksSymbol
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --plugin ${_no_symbol_plugin} RC 1
  STDERR_HAS "Error loading plugin '${_no_symbol_plugin}': ")
canopy_tool_test(CanopyValidate.Fails_WhenPluginThrowsANonException
  TOOL canopy ARGS validate ${_data}/replay_tree.xml --plugin ${_throwing_plugin} RC 1
  ENV CANOPY_THROW_AT=registration
  STDERR_HAS "Error loading plugin '${_throwing_plugin}': unknown exception")
canopy_tool_test(CanopyValidate.Fails_WhenANodeConstructorThrowsANonException
  TOOL canopy ARGS validate ${_data}/needs_plugins/throwing_node_tree.xml
                   --plugin ${_throwing_plugin} RC 1
  STDERR_HAS "Error: ${_data}/needs_plugins/throwing_node_tree.xml: creating the tree threw "
             "an exception that is not a std::exception")

# replay: the logs are written by canopy_make_btlog first (a fixture).
add_executable(canopy_make_btlog make_btlog.cpp)
target_link_libraries(canopy_make_btlog PRIVATE BT::behaviortree_cpp btcpp_build_flags)
add_test(NAME tools.MakeBtlog.WritesLogs
  COMMAND canopy_make_btlog ${_data}/replay_tree.xml ${_logs})
set_tests_properties(tools.MakeBtlog.WritesLogs PROPERTIES
  FIXTURES_SETUP canopy_btlogs TIMEOUT 30)

canopy_tool_test(CanopyReplay.ListsNodesAndTransitions_WhenLog NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/mission.btlog
  STDOUT_HAS "${_logs}/mission.btlog: tree 'Mission', 6 nodes, "
             "    1  Control    mission (Sequence)\n"
             "    4  SubTree    land (Land)\n"
             "[0.000]: mission IDLE -> RUNNING\n"
             "[1.500]: fly RUNNING -> SUCCESS\n"
  STDERR_EMPTY)
canopy_tool_test(CanopyReplay.PrintsTransitionsInOrder_WhenTransitionsOnly NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/mission.btlog --transitions-only
  STDOUT_FILE ${_data}/mission_transitions.txt STDERR_EMPTY)
# <test name suffix>:<file written by canopy_make_btlog>
foreach(case Garbage:garbage Truncated:truncated MalformedTreeXml:bad_xml
             UnknownUid:unknown_uid NulInTreeXml:nul_xml BadUtf8InTreeXml:bad_utf8_xml
             RepeatedAttributeInTreeXml:repeated_attr ControlCharacterReference:control_ref
             SurrogateReference:surrogate_ref NonCharacterReference:nonchar_ref
             RawControlCharacter:raw_control RawNonCharacter:raw_nonchar)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 suffix)
  list(GET case 1 log)
  canopy_tool_test(CanopyReplay.Fails_When${suffix} NEEDS_LOGS
    TOOL canopy ARGS replay ${_logs}/${log}.btlog RC 1
    STDERR_HAS "Error: Invalid .btlog file ${_logs}/${log}.btlog")
endforeach()
canopy_tool_test(CanopyReplay.ReadsACharacterReferenceWithLeadingZeros NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/leading_zeros_ref.btlog
  STDOUT_HAS "xA" STDERR_EMPTY)
# <Action ID="My Node">: the element names the type, the ID the node (it was
# listed as "?  My Node (Action)").
canopy_tool_test(CanopyReplay.ReadsTheExplicitFormOfANode NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/explicit_form.btlog
  STDOUT_HAS "    2  Action     My Node::2 (My Node)\n" "[0.000]: My Node RUNNING -> SUCCESS\n"
  STDERR_EMPTY)
# A name's newline, carriage return, tab, C1 controls and separators are
# escaped, not printed, and a backslash is doubled.
canopy_tool_test(CanopyReplay.EscapesControlCharactersOfANameDecodedFromReferences NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/newline_ref.btlog
  STDOUT_HAS "[0.000]: x\\n[9.999]: fake\\r\\t\\u0085\\u2028\\\\ IDLE -> RUNNING\n"
  STDERR_EMPTY)
# Raw line ends and tabs in a value are spaces, as XML and the library read them.
canopy_tool_test(CanopyReplay.ReadsRawLineEndsAndTabsOfAValueAsSpaces NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/raw_whitespace.btlog
  STDOUT_HAS "[0.000]: xa  b c IDLE -> RUNNING\n"
  STDERR_EMPTY)
canopy_tool_test(CanopyReplay.SkipsDoctype_WhenItHasAnInternalSubset NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/doctype.btlog
  STDOUT_HAS "${_logs}/doctype.btlog: tree 'Mission', 6 nodes, " STDERR_EMPTY)
canopy_tool_test(CanopyReplay.SkipsManyDoctypesInLinearTime NEEDS_LOGS
  TOOL canopy ARGS replay ${_logs}/many_doctypes.btlog
  STDOUT_HAS "${_logs}/many_doctypes.btlog: tree 'Mission', 6 nodes, " STDERR_EMPTY)
canopy_tool_test(CanopyReplay.Fails_WhenFileIsMissing
  TOOL canopy ARGS replay ${_logs}/no_such.btlog RC 1
  STDERR_HAS "Error: " "no_such.btlog")
# A device that never ends, and a directory: a bounded read, not a hang or
# an exhausted memory.
canopy_tool_test(CanopyReplay.Fails_WhenFileNeverEnds
  TOOL canopy ARGS replay /dev/zero RC 1
  STDERR_HAS "Error: Cannot open the .btlog file /dev/zero: it is larger than 256 MiB")
canopy_tool_test(CanopyReplay.Fails_WhenFileIsADirectory
  TOOL canopy ARGS replay ${_data}/invalid RC 1
  STDERR_HAS "Error: Cannot open the .btlog file ${_data}/invalid: it is a directory")
canopy_tool_test(CanopyReplay.SaysWhy_WhenFileIsMissing
  TOOL canopy ARGS replay ${_data}/no_such.btlog RC 1
  STDERR_HAS "Error: Cannot open the .btlog file ${_data}/no_such.btlog: No such file or directory")
canopy_tool_test(CanopyReplay.Fails_WhenNoFile
  TOOL canopy ARGS replay RC 1 STDERR_HAS "Error: missing the .btlog file")

#---------------------------------------------------------------- out of memory
# Each tool run again and again with one of its allocations failing (malloc,
# calloc, realloc and operator new, through a preloaded library), checked by
# oom_sweep: every run either ends as if nothing had failed or exits 1 saying
# memory ran out; never a crash, a hang, a wrong result or a blamed input.
# The default run samples the allocations (24 or 40 spread over the run,
# docs/tools.md: "Out of memory, tested"); `oom_sweep --all` goes through
# every one.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # Not linked with btcpp_build_flags: a sanitizer's runtime in the shim
  # itself would be loaded before the tool's, which ASan refuses.
  add_library(canopy_fail_alloc_shim SHARED fail_alloc_shim.cpp)
  target_compile_options(canopy_fail_alloc_shim PRIVATE -Wall -Wextra)
  target_link_libraries(canopy_fail_alloc_shim PRIVATE ${CMAKE_DL_LIBS})
  add_executable(oom_sweep oom_sweep.cpp)
  target_link_libraries(oom_sweep PRIVATE btcpp_build_flags)

  # canopy_oom_test(<name> [ONCE] [LOSSY] [RUNS <n>] [EXPECT_EXIT <code>] [NEEDS_LOGS]
  #                 TOOL <target> ARGS ...)
  function(canopy_oom_test name)
    cmake_parse_arguments(PARSE_ARGV 1 T "ONCE;LOSSY;NEEDS_LOGS" "TOOL;RUNS;EXPECT_EXIT" "ARGS")
    set(options --shim $<TARGET_FILE:canopy_fail_alloc_shim>)
    if(T_ONCE)
      list(APPEND options --once)
    endif()
    if(T_LOSSY)
      list(APPEND options --lossy)
    endif()
    if(DEFINED T_RUNS)
      list(APPEND options --runs ${T_RUNS})
    endif()
    if(DEFINED T_EXPECT_EXIT)
      list(APPEND options --expect-exit ${T_EXPECT_EXIT})
    endif()
    add_test(NAME tools.OutOfMemory.${name}
      COMMAND oom_sweep ${options} -- $<TARGET_FILE:${T_TOOL}> ${T_ARGS})
    # Label "oom": `ctest -LE oom` leaves these out of a quick local run.
    set_tests_properties(tools.OutOfMemory.${name} PROPERTIES TIMEOUT 300 LABELS oom)
    if(T_NEEDS_LOGS)
      set_tests_properties(tools.OutOfMemory.${name} PROPERTIES FIXTURES_REQUIRED canopy_btlogs)
    endif()
  endfunction()

  canopy_oom_test(ValidateAGoodFile ONCE RUNS 16 TOOL canopy
    ARGS validate ${_data}/replay_tree.xml)
  canopy_oom_test(ValidateAGoodFileFromOneOn RUNS 12 TOOL canopy
    ARGS validate ${_data}/two_trees.xml)
  canopy_oom_test(ValidateAnInvalidFile ONCE RUNS 12 EXPECT_EXIT 1 TOOL canopy
    ARGS validate ${_data}/invalid/includes_bad_tree.xml)
  canopy_oom_test(ValidateStrictWithWarnings ONCE RUNS 12 EXPECT_EXIT 1 TOOL canopy
    ARGS validate --strict ${_data}/warning_tree.xml)
  canopy_oom_test(Replay ONCE RUNS 24 NEEDS_LOGS TOOL canopy
    ARGS replay ${_logs}/mission.btlog)
  canopy_oom_test(ValidateWithAPlugin ONCE RUNS 16 TOOL canopy
    ARGS validate ${_data}/needs_plugins/plugin_tree.xml --plugin ${_plugin})
  canopy_oom_test(NodesModel ONCE RUNS 24 TOOL canopy ARGS nodes-model --plugin ${_plugin})
  canopy_oom_test(Xsd ONCE RUNS 24 TOOL canopy ARGS xsd)
  canopy_oom_test(Bt4NodesModel ONCE RUNS 24 TOOL bt4_nodes_model ARGS --include-builtin)
  canopy_oom_test(Bt4PluginManifest ONCE RUNS 24 TOOL bt4_plugin_manifest ARGS ${_plugin})

  # The library as an application uses it: a tree with scripts, an
  # asynchronous action and a SubTree, run to its end with the file loggers
  # attached (oom_tree_run.cpp). A logger that lost records must say so.
  add_executable(oom_tree_run oom_tree_run.cpp)
  target_link_libraries(oom_tree_run PRIVATE BT::behaviortree_cpp btcpp_build_flags)
  if(BTCPP_SQLITE_LOGGING)
    target_compile_definitions(oom_tree_run PRIVATE CANOPY_WITH_SQLITE)
    target_link_libraries(oom_tree_run PRIVATE SQLite::SQLite3)
  endif()
  canopy_oom_test(RunATreeWithLoggers ONCE LOSSY TOOL oom_tree_run
    ARGS ${CMAKE_CURRENT_BINARY_DIR}/oom_tree_run_once)
  canopy_oom_test(RunATreeWithLoggersFromOneOn LOSSY TOOL oom_tree_run
    ARGS ${CMAKE_CURRENT_BINARY_DIR}/oom_tree_run_from_one_on)

  # Time and threads: Sleep, Delay, Timeout, a ThreadedAction, on the steady
  # clock and on a ManualClock (oom_timers_run.cpp).
  add_executable(oom_timers_run oom_timers_run.cpp)
  target_link_libraries(oom_timers_run PRIVATE BT::behaviortree_cpp btcpp_build_flags)
  canopy_oom_test(RunTimersAndThreads ONCE RUNS 24 TOOL oom_timers_run)
  canopy_oom_test(RunTimersAndThreadsFromOneOn RUNS 16 TOOL oom_timers_run)
endif()
