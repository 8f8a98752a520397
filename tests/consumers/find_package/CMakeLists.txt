# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
cmake_minimum_required(VERSION 3.16)
project(canopy_consumer CXX)
find_package(behaviortree_cpp REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer BT::behaviortree_cpp)
