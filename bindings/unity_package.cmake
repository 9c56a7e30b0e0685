# unity_package: the Unity package (UPM layout) assembled under the build tree, ready for Unity's
# Package Manager (Add package from disk... -> <build>/unity/com.sandwater.sandwater/package.json):
#   package.json, CHANGELOG.md, Runtime/ (the C# bindings and their .asmdef), Samples~/ (the sample,
#   which the Package Manager imports on request), Documentation~/, Plugins/x86_64/libsandwater.so
#   (and sandwater.dll where SANDWATER_WINDOWS_DLL names one),
#   and a .meta file with a fixed GUID beside every asset and folder (committed in bindings/unity,
#   the library's too: a package used read-only gets no generated ones).
# Built with the library (ALL): a copy, so cheap. tests/unity checks its layout.
set(sw_unity_source ${PROJECT_SOURCE_DIR}/bindings/unity)
set(SANDWATER_UNITY_PACKAGE_DIR ${PROJECT_BINARY_DIR}/unity/com.sandwater.sandwater)

# package.json carries the library's version; a mismatch is a release mistake, caught here.
file(READ ${sw_unity_source}/package.json sw_package_json)
string(REGEX MATCH "\"version\"[ \t]*:[ \t]*\"([0-9.]+)\"" sw_unused "${sw_package_json}")
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "bindings/unity/package.json has version '${CMAKE_MATCH_1}', the project is ${PROJECT_VERSION}")
endif()

# The Windows library (the windows preset's sandwater.dll, cross-compiled with MinGW-w64: make
# unity-package-windows) goes in beside the .so when given; without it the package leaves out its
# .meta too, so that every .meta still has its asset.
set(SANDWATER_WINDOWS_DLL "" CACHE FILEPATH "sandwater.dll to put in the Unity package (Plugins/x86_64); empty: none")
if(SANDWATER_WINDOWS_DLL AND NOT EXISTS "${SANDWATER_WINDOWS_DLL}")
  message(FATAL_ERROR "SANDWATER_WINDOWS_DLL is ${SANDWATER_WINDOWS_DLL}, which does not exist (build the windows preset first)")
endif()
set(sw_dll_in_package ${SANDWATER_UNITY_PACKAGE_DIR}/Plugins/x86_64/sandwater.dll)
if(SANDWATER_WINDOWS_DLL)
  set(sw_windows_step ${CMAKE_COMMAND} -E copy ${SANDWATER_WINDOWS_DLL} ${sw_dll_in_package})
else()
  set(sw_windows_step ${CMAKE_COMMAND} -E rm -f ${sw_dll_in_package}.meta)
endif()

file(GLOB_RECURSE sw_unity_files CONFIGURE_DEPENDS ${sw_unity_source}/*)
set(sw_stamp ${PROJECT_BINARY_DIR}/unity/package.stamp)
add_custom_command(OUTPUT ${sw_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SANDWATER_UNITY_PACKAGE_DIR}
  # The whole source folder, .meta files included (its hidden .gitkeep is ignored by Unity).
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${sw_unity_source} ${SANDWATER_UNITY_PACKAGE_DIR}
  # The real file under the name DllImport("sandwater") looks for (not the soname symlink).
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:sandwater> ${SANDWATER_UNITY_PACKAGE_DIR}/Plugins/x86_64/libsandwater.so
  COMMAND ${sw_windows_step}
  COMMAND ${CMAKE_COMMAND} -E touch ${sw_stamp}
  DEPENDS sandwater ${sw_unity_source}/package.json ${sw_unity_files} ${SANDWATER_WINDOWS_DLL}
  COMMENT "Assembling the Unity package in ${SANDWATER_UNITY_PACKAGE_DIR}" VERBATIM)
add_custom_target(unity_package ALL DEPENDS ${sw_stamp})
