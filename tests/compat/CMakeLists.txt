# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Programs written against the 4.x API, built unchanged, and code that must
# not compile (the registration and port checks are compile-time).
btcpp_unit_test(compat_user_style user_style_test.cpp)

set(compile_fail_cases
  abstract_node
  constructor_without_ports
  non_copyable_port_value
  not_a_node
  ports_without_constructor)
foreach(name ${compile_fail_cases})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${name}.cpp)
  add_test(NAME compile_fail_${name}
    COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
      -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -DSOURCE=${source}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/run_compile_fail.cmake)
endforeach()
