# A project outside sandwater that finds an installed copy, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(sandwater_consumer C)
find_package(sandwater 0.1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE sandwater::sandwater)
