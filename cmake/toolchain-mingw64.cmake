# toolchain-mingw64.cmake - cross-build for 64-bit Windows with Debian's
# mingw-w64 (scripts/windows.sh).  SL_SYSROOT, when set, is where the
# cross-built freeglut, libpng and inih live; find_* look only there and in
# mingw's own tree, never in the host's /usr.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(SL_MINGW_HOST x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${SL_MINGW_HOST}-gcc)
set(CMAKE_CXX_COMPILER ${SL_MINGW_HOST}-g++)
set(CMAKE_RC_COMPILER ${SL_MINGW_HOST}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${SL_MINGW_HOST})
if(DEFINED ENV{SL_SYSROOT})
  set(SL_SYSROOT $ENV{SL_SYSROOT} CACHE PATH "Cross-built dependencies")
endif()
if(SL_SYSROOT)
  list(PREPEND CMAKE_FIND_ROOT_PATH ${SL_SYSROOT})
  set(CMAKE_PREFIX_PATH ${SL_SYSROOT})
endif()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
