# ctest driver: the Unity package under the build tree has the UPM layout, the built library, and
# what Unity needs to use it read-only (from disk, git or a registry, where it writes nothing):
# - the files a user meets: package.json, CHANGELOG.md, the bindings, the sample, the docs;
# - a .meta beside every asset and folder (Unity ignores an asset without one in an immutable
#   package), none without its asset, each with its own GUID (32 hex digits), folders marked so;
#   inside Samples~ too (its contents are copied into Assets/ with their .meta files on import),
#   not inside Documentation~ (never imported); each GUID the MD5 of "com.sandwater.sandwater:" and the
#   asset's path in the package;
# - the data draw's shaders: each .shader with a ShaderImporter .meta, each include with a
#   ShaderIncludeImporter one, and SandWaterDataDraw.cs.meta's default references naming the shaders'
#   GUIDs (the Editor fills the component's shader fields from them);
# - the library's import settings: a native plugin for the Editor and Standalone on Linux x86_64,
#   loaded at startup (so that it receives UnityPluginLoad and the graphics device events);
# - package.json: the Unity version it targets, and each sample's folder present;
# - CHANGELOG.md: an entry for the package's version.
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST) in script mode
foreach(f package.json CHANGELOG.md Runtime/SandWater.asmdef Runtime/Native.cs Runtime/NativeUnity.cs
          Runtime/World.cs Runtime/HostedWorld.cs Runtime/SnapshotBuffers.cs Runtime/Unity/SandWaterEvents.cs
          Runtime/Unity/SandWaterCameraDraw.cs Runtime/Unity/SandWaterDataDraw.cs Runtime/Shaders/SandWaterGrains.shader
          Runtime/Shaders/SandWaterWater.shader Runtime/Shaders/SandWaterParticles.cginc
          Samples~/SandAndWater/SandWaterSample.cs Samples~/SandAndWater/README.md Documentation~/sandwater.md
          Plugins/x86_64/libsandwater.so)
  if(NOT EXISTS "${PACKAGE}/${f}")
    message(FATAL_ERROR "the Unity package ${PACKAGE} lacks ${f} (build the unity_package target)")
  endif()
endforeach()
if(IS_SYMLINK "${PACKAGE}/Plugins/x86_64/libsandwater.so")
  message(FATAL_ERROR "Plugins/x86_64/libsandwater.so is a symlink; Unity needs the file")
endif()
file(SHA256 "${PACKAGE}/Plugins/x86_64/libsandwater.so" packaged)
file(SHA256 "${LIBRARY}" built)
if(NOT packaged STREQUAL built)
  message(FATAL_ERROR "the packaged libsandwater.so is not the library built here (rebuild unity_package)")
endif()
file(READ "${PACKAGE}/package.json" json)
if(NOT json MATCHES "\"name\"[ \t]*:[ \t]*\"com\\.sandwater\\.sandwater\"")
  message(FATAL_ERROR "package.json names no com.sandwater.sandwater package")
endif()

# .meta files: one per asset and folder, each GUID once.
file(GLOB_RECURSE entries LIST_DIRECTORIES true RELATIVE "${PACKAGE}" "${PACKAGE}/*")
set(guids "")
set(assets 0)
foreach(e ${entries})
  get_filename_component(name "${e}" NAME)
  if(name MATCHES "^\\." OR e MATCHES "^Documentation~" OR e STREQUAL "Samples~")
    continue()  # hidden, never imported, or the samples' own root (its contents are the assets)
  endif()
  if(e MATCHES "\\.meta$")
    string(REGEX REPLACE "\\.meta$" "" asset "${e}")
    if(NOT EXISTS "${PACKAGE}/${asset}")
      message(FATAL_ERROR "${e} has no asset beside it")
    endif()
    file(READ "${PACKAGE}/${e}" meta)
    if(NOT meta MATCHES "^fileFormatVersion: 2\n" OR NOT meta MATCHES "\nguid: ([0-9a-f]+)\n")
      message(FATAL_ERROR "${e} is not a Unity .meta file (fileFormatVersion 2 and a guid)")
    endif()
    string(REGEX MATCH "\nguid: ([0-9a-f]+)\n" unused "${meta}")
    set(g "${CMAKE_MATCH_1}")
    string(LENGTH "${g}" glen)
    if(NOT glen EQUAL 32)
      message(FATAL_ERROR "${e}: its guid ${g} is not 32 hex digits")
    endif()
    if(g IN_LIST guids)
      message(FATAL_ERROR "${e}: its guid ${g} is another asset's too")
    endif()
    string(MD5 fixed "com.sandwater.sandwater:${asset}")  # the package's rule: stable, and never another's
    if(NOT g STREQUAL fixed)
      message(FATAL_ERROR "${e}: its guid ${g} is not md5(\"com.sandwater.sandwater:${asset}\") = ${fixed}")
    endif()
    list(APPEND guids "${g}")
    if(IS_DIRECTORY "${PACKAGE}/${asset}" AND NOT meta MATCHES "\nfolderAsset: yes\n")
      message(FATAL_ERROR "${e} is a folder's, without folderAsset: yes")
    endif()
  else()
    math(EXPR assets "${assets} + 1")
    if(NOT EXISTS "${PACKAGE}/${e}.meta")
      message(FATAL_ERROR "${e} has no .meta file: Unity ignores it in a read-only package")
    endif()
  endif()
endforeach()
list(LENGTH guids metas)

# The shaders' importers, and the data draw's default references to them.
file(GLOB_RECURSE shader_files RELATIVE "${PACKAGE}" "${PACKAGE}/*.shader" "${PACKAGE}/*.cginc" "${PACKAGE}/*.hlsl")
foreach(f ${shader_files})
  if(f MATCHES "^Documentation~")
    continue()
  endif()
  file(READ "${PACKAGE}/${f}.meta" meta)
  if(f MATCHES "\\.shader$")
    set(importer "ShaderImporter:")
  else()
    set(importer "ShaderIncludeImporter:")
  endif()
  string(FIND "${meta}" "\n${importer}\n" at)
  if(at LESS 0)
    message(FATAL_ERROR "${f}.meta is not a ${importer} .meta: Unity would import ${f} as something else")
  endif()
endforeach()
file(READ "${PACKAGE}/Runtime/Unity/SandWaterDataDraw.cs.meta" draw_meta)
foreach(pair "grainShader:SandWaterGrains" "waterShader:SandWaterWater")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 field)
  list(GET pair 1 shader)
  file(READ "${PACKAGE}/Runtime/Shaders/${shader}.shader.meta" shader_meta)
  string(REGEX MATCH "\nguid: ([0-9a-f]+)\n" unused "${shader_meta}")
  set(want "  - ${field}: {fileID: 4800000, guid: ${CMAKE_MATCH_1}, type: 3}\n")
  string(FIND "${draw_meta}" "${want}" at)
  if(at LESS 0)
    message(FATAL_ERROR "SandWaterDataDraw.cs.meta's defaultReferences lack '${field}' naming ${shader}.shader (${CMAKE_MATCH_1})")
  endif()
endforeach()

# A native library's import settings: its .meta under Plugins/x86_64 holds every text of the list.
function(check_plugin_meta meta platform)
  file(READ "${PACKAGE}/Plugins/x86_64/${meta}" text)
  foreach(want "PluginImporter:" "isPreloaded: 1" ${ARGN})
    string(FIND "${text}" "${want}" at)
    if(at LESS 0)
      string(REPLACE "\n" "\\n" shown "${want}")
      message(FATAL_ERROR "${meta} lacks '${shown}': Unity would not load it as the ${platform} x86_64 plugin")
    endif()
  endforeach()
endfunction()

# The library's import settings.
check_plugin_meta(libsandwater.so.meta Linux
  "Editor: Editor\n    second:\n      enabled: 1\n      settings:\n        CPU: x86_64\n        DefaultValueInitialized: true\n        OS: Linux"
  "Standalone: Linux64\n    second:\n      enabled: 1\n      settings:\n        CPU: x86_64")

# The Windows library, where the package carries one (SANDWATER_WINDOWS_DLL: make
# unity-package-windows): a PE file, with the Windows x86_64 import settings.
if(EXISTS "${PACKAGE}/Plugins/x86_64/sandwater.dll")
  file(READ "${PACKAGE}/Plugins/x86_64/sandwater.dll" dll_head LIMIT 2 HEX)
  if(NOT dll_head STREQUAL "4d5a")
    message(FATAL_ERROR "Plugins/x86_64/sandwater.dll is not a Windows library (no MZ header)")
  endif()
  check_plugin_meta(sandwater.dll.meta Windows
    "Editor: Editor\n    second:\n      enabled: 1\n      settings:\n        CPU: x86_64\n        DefaultValueInitialized: true\n        OS: Windows"
    "Standalone: Win64\n    second:\n      enabled: 1\n      settings:\n        CPU: x86_64"
    "Standalone: Linux64\n    second:\n      enabled: 0")
  message(STATUS "the package carries sandwater.dll for Windows x86_64")
endif()

# package.json: the Unity version, the samples; CHANGELOG.md: this version.
if(NOT json MATCHES "\"unity\"[ \t]*:[ \t]*\"20[0-9][0-9]\\.[0-9]+\"")
  message(FATAL_ERROR "package.json gives no Unity version (\"unity\": \"2021.3\")")
endif()
string(REGEX MATCHALL "\"path\"[ \t]*:[ \t]*\"[^\"]+\"" sample_paths "${json}")
if(NOT sample_paths)
  message(FATAL_ERROR "package.json lists no samples")
endif()
foreach(p ${sample_paths})
  string(REGEX REPLACE ".*\"([^\"]+)\"$" "\\1" dir "${p}")
  if(NOT IS_DIRECTORY "${PACKAGE}/${dir}" OR NOT dir MATCHES "^Samples~/")
    message(FATAL_ERROR "package.json's sample ${dir} is not a folder under Samples~")
  endif()
endforeach()
string(REGEX MATCH "\"version\"[ \t]*:[ \t]*\"([0-9.]+)\"" unused "${json}")
set(version "${CMAKE_MATCH_1}")
file(READ "${PACKAGE}/CHANGELOG.md" changelog)
string(FIND "${changelog}" "## [${version}]" at)
if(at LESS 0)
  message(FATAL_ERROR "CHANGELOG.md has no entry '## [${version}]' for the package's version")
endif()
message(STATUS "Unity package layout OK: ${PACKAGE} (${assets} assets and folders, each with its .meta: ${metas} GUIDs)")
