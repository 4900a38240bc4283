# Fully static executables (ROTPROOF_STATIC): rotproof answers one question per process, and
# loading the 28 shared libraries GiNaC, CLN and cairo pull in costs about 10 ms per start on
# the reference machine against 1-3 ms for a static binary (tests/bench/README.md), which is
# most of a step-90 run. The libraries stay static archives either way; only executables
# change, and the installed CMake package still links GiNaC as its consumers find it. Our own
# archives stay position-independent code for that package's consumers, which Debian links as
# PIE.
option(ROTPROOF_STATIC "Link executables statically (default on; ignored with sanitizers or fuzzing)" ON)
# What this configuration does, without touching the cached choice: a directory configured once
# with sanitizers and then without them links statically again.
set(ROTPROOF_LINK_STATIC ${ROTPROOF_STATIC})
if(ROTPROOF_SANITIZE OR ROTPROOF_FUZZ)
  if(ROTPROOF_STATIC)
    message(STATUS "ROTPROOF_STATIC ignored: the sanitizer runtimes need a dynamic executable")
  endif()
  set(ROTPROOF_LINK_STATIC OFF)
endif()

if(ROTPROOF_LINK_STATIC)
  # Plain -static, not -static-pie: a static PIE relocates itself at every start (15,700
  # relocations, writing into 47 pages of .data.rel.ro and more), which was about a fifth of
  # start-up here; a step-15 table run went 32.3 -> 29.9 ms and conventions 9.5 -> 7.1 ms
  # (tests/bench/README.md). The code stays position-independent all the same.
  # --eh-frame-hdr: the sorted lookup table of frame entries, which both compilers omit from
  # static links unless asked. The start files of plain -static register every frame entry
  # instead, and the first exception thrown (--help, --version, any error) then sorts them all
  # (about 4 ms for this binary): rotproof_allocator (below) leaves them unregistered, so that
  # the unwinder uses the table, as it does in a static PIE.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-static>
                   $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-Wl,--eh-frame-hdr>)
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

# rotproof_allocator: what an executable links for its allocator. Static builds take jemalloc
# (libjemalloc-dev) with transparent huge pages (src/cli/jemalloc_options.cpp says why), whole,
# so that its malloc replaces glibc's; other builds keep the default allocator.
# Static builds also get, through it, the no-op registration of frame entries that the linker
# puts in place of libgcc's (src/cli/static_unwind.cpp; see the link options above).
add_library(rotproof_allocator INTERFACE)
if(ROTPROOF_LINK_STATIC)
  target_sources(rotproof_allocator INTERFACE ${PROJECT_SOURCE_DIR}/src/cli/static_unwind.cpp)
  target_link_options(rotproof_allocator INTERFACE -Wl,--wrap=__register_frame_info -Wl,--wrap=__deregister_frame_info)
  find_library(ROTPROOF_JEMALLOC NAMES libjemalloc_pic.a)
  if(NOT ROTPROOF_JEMALLOC)
    message(FATAL_ERROR "ROTPROOF_STATIC: libjemalloc_pic.a not found; install libjemalloc-dev "
                        "or configure with -DROTPROOF_STATIC=OFF")
  endif()
  target_sources(rotproof_allocator INTERFACE ${PROJECT_SOURCE_DIR}/src/cli/jemalloc_options.cpp)
  target_link_libraries(rotproof_allocator INTERFACE -Wl,--whole-archive ${ROTPROOF_JEMALLOC} -Wl,--no-whole-archive)
endif()

# fmt ships no static archive on Debian: static builds compile it into each user instead.
if(ROTPROOF_LINK_STATIC)
  set(ROTPROOF_FMT fmt::fmt-header-only)
else()
  set(ROTPROOF_FMT fmt::fmt)
endif()
