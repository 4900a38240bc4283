# Everything about linking: the default is an ordinary dynamically linked executable against
# Debian's shared libraries; ROTPROOF_STATIC=ON (opt-in) gives one self-contained static
# executable for people who ship a single file. Both take jemalloc as the allocator; the
# sanitizer and fuzz builds keep their own.
option(ROTPROOF_STATIC "Link executables statically: one self-contained file (default off; ignored with sanitizers or fuzzing)" OFF)
# What this configuration does, without touching the cached choice: a directory configured once
# with sanitizers and then without them links as asked again.
set(ROTPROOF_LINK_STATIC ${ROTPROOF_STATIC})
if(ROTPROOF_SANITIZE OR ROTPROOF_FUZZ)
  if(ROTPROOF_STATIC)
    message(STATUS "ROTPROOF_STATIC ignored: the sanitizer runtimes need a dynamic executable")
  endif()
  set(ROTPROOF_LINK_STATIC OFF)
endif()

# Our archives are position-independent either way: the installed CMake package hands them to
# consumers that Debian links as PIE.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(ROTPROOF_LINK_STATIC)
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-static>)
endif()

# rotproof_use_static_archives(PREFIX): when static, point the imported target PkgConfig::PREFIX
# (from pkg_check_modules(PREFIX ... IMPORTED_TARGET ...)) at the archives `pkg-config --static`
# names instead of the shared objects, after checking that every archive is installed.
function(rotproof_use_static_archives prefix)
  if(NOT ROTPROOF_LINK_STATIC)
    return()
  endif()
  set(missing "")
  foreach(lib IN LISTS ${prefix}_STATIC_LIBRARIES)
    if(lib MATCHES "^(m|pthread|dl|rt|c)$")
      continue()  # part of glibc's static libc
    endif()
    find_library(ROTPROOF_ARCHIVE_${lib} NAMES lib${lib}.a HINTS ${${prefix}_STATIC_LIBRARY_DIRS})
    if(NOT ROTPROOF_ARCHIVE_${lib})
      list(APPEND missing lib${lib}.a)
    endif()
  endforeach()
  if(missing)
    message(FATAL_ERROR "ROTPROOF_STATIC: ${prefix} needs ${missing}, which are not installed; "
                        "install the matching -dev packages or configure with -DROTPROOF_STATIC=OFF")
  endif()
  set_property(TARGET PkgConfig::${prefix} PROPERTY INTERFACE_LINK_LIBRARIES ${${prefix}_STATIC_LIBRARIES})
  set_property(TARGET PkgConfig::${prefix} PROPERTY INTERFACE_LINK_DIRECTORIES ${${prefix}_STATIC_LIBRARY_DIRS})
  set_property(TARGET PkgConfig::${prefix} PROPERTY INTERFACE_LINK_OPTIONS ${${prefix}_STATIC_LDFLAGS_OTHER})
endfunction()

# rotproof_allocator: what an executable links for its allocator. jemalloc (libjemalloc-dev)
# with the options of src/cli/jemalloc_options.cpp, which it reads from the executable's
# `malloc_conf` at start-up: the shared library in the ordinary build, the archive linked whole
# in the static one (so that its malloc replaces glibc's). Sanitizer and fuzz builds: none.
add_library(rotproof_allocator INTERFACE)
if(NOT ROTPROOF_SANITIZE AND NOT ROTPROOF_FUZZ)
  if(ROTPROOF_LINK_STATIC)
    find_library(ROTPROOF_JEMALLOC_ARCHIVE NAMES libjemalloc_pic.a)
    set(jemalloc ${ROTPROOF_JEMALLOC_ARCHIVE})
  else()
    find_library(ROTPROOF_JEMALLOC_SHARED NAMES jemalloc)
    set(jemalloc ${ROTPROOF_JEMALLOC_SHARED})
  endif()
  if(NOT jemalloc)
    message(FATAL_ERROR "jemalloc not found: install libjemalloc-dev")
  endif()
  target_sources(rotproof_allocator INTERFACE ${PROJECT_SOURCE_DIR}/src/cli/jemalloc_options.cpp)
  if(ROTPROOF_LINK_STATIC)
    target_link_libraries(rotproof_allocator INTERFACE -Wl,--whole-archive ${jemalloc} -Wl,--no-whole-archive)
  else()
    target_link_libraries(rotproof_allocator INTERFACE ${jemalloc})
  endif()
endif()

# fmt ships no static archive on Debian: static builds compile it into each user instead.
if(ROTPROOF_LINK_STATIC)
  set(ROTPROOF_FMT fmt::fmt-header-only)
else()
  set(ROTPROOF_FMT fmt::fmt)
endif()
