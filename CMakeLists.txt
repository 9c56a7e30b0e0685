cmake_minimum_required(VERSION 3.20)
project(sandwater VERSION 0.1.0 LANGUAGES C CXX)

# sandwater: the simulator library (plugin/), its C ABI (capi/), bindings, samples and tests.
option(SANDWATER_BUILD_TESTS "Build the C/C++ test programs (needs GoogleTest)" ON)
option(SANDWATER_BUILD_SAMPLES "Build the sample scenes and the benchmark" ON)
option(SANDWATER_BUILD_PYTHON "Build the Python module (set by scikit-build-core)" OFF)
option(SANDWATER_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; the fuzz preset)" OFF)
if(DEFINED SKBUILD)
  set(SANDWATER_BUILD_PYTHON ON)
  set(SANDWATER_BUILD_TESTS OFF)
  set(SANDWATER_BUILD_SAMPLES OFF)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

if(WIN32)
  # The DLL beside the programs that load it (the tests, run under Wine when cross-compiled).
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

add_subdirectory(plugin)
if(NOT SANDWATER_BUILD_PYTHON AND NOT WIN32)
  include(bindings/unity_package.cmake)  # the Unity package (Linux): target unity_package
endif()

if(SANDWATER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SANDWATER_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(SANDWATER_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()

# find_package(sandwater) for consumers after cmake --install
if(NOT SANDWATER_BUILD_PYTHON)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS sandwater EXPORT sandwaterTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY capi/include/sandwater DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT sandwaterTargets NAMESPACE sandwater::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sandwater)
  configure_package_config_file(capi/sandwaterConfig.cmake.in
          ${CMAKE_CURRENT_BINARY_DIR}/sandwaterConfig.cmake
          INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sandwater)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sandwaterConfigVersion.cmake
          COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sandwaterConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/sandwaterConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sandwater)
endif()
