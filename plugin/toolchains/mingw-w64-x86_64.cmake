# Cross-compiling the library for Windows x86_64 with MinGW-w64 (Debian: g++-mingw-w64-x86-64-posix,
# the POSIX-threads flavour, for std::thread): the windows preset (CMakePresets.json, make windows).
# The C and C++ runtimes and winpthreads are linked in statically, so that sandwater.dll needs only
# what Windows has (KERNEL32, msvcrt). Eigen is header-only: the host's is used.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc-posix)
set(CMAKE_CXX_COMPILER x86_64-w64-mingw32-g++-posix)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)
set(CMAKE_FIND_ROOT_PATH /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# printf with C99 formats (%zu) instead of msvcrt's.
set(CMAKE_C_FLAGS_INIT "-D__USE_MINGW_ANSI_STDIO=1")
set(CMAKE_CXX_FLAGS_INIT "-D__USE_MINGW_ANSI_STDIO=1")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-static")
# The test programs run under Wine where it is installed (ctest --preset windows).
find_program(SANDWATER_WINE NAMES wine64 wine)
if(SANDWATER_WINE)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SANDWATER_WINE})
endif()
