# Include roots of the layers (core, proofs, report, validate, cli): a target sees a layer's
# headers only when it links that layer; tests/layers checks that each target links exactly the
# layers it includes.

# rotproof_layer(TARGET [PREFIX NAME]): TARGET is a layer; whoever links it may include its
# headers, and nothing else of the source tree comes with them.
#   PREFIX NAME: its headers are included as "NAME/file.hpp". The root handed out is a directory
#     of the build tree holding a single symbolic link, NAME -> TARGET's source directory: the
#     headers stay where they are, and src/ is never a root (it would offer every layer at once).
#   no PREFIX: its headers are included by bare name from its source directory itself, which
#     holds that layer's files only.
function(rotproof_layer target)
  cmake_parse_arguments(ARG "" "PREFIX" "" ${ARGN})
  get_target_property(dir ${target} SOURCE_DIR)
  if(ARG_PREFIX)
    set(root ${PROJECT_BINARY_DIR}/layers/${target})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${dir} ${root}/${ARG_PREFIX} SYMBOLIC RESULT failed)
    if(failed)
      message(FATAL_ERROR "rotproof_layer: cannot link ${root}/${ARG_PREFIX} to ${dir}: ${failed}")
    endif()
  else()
    set(root ${dir})
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  # What tests/layers reads back to know the layers and their roots.
  set_target_properties(${target} PROPERTIES ROTPROOF_LAYER_PREFIX "${ARG_PREFIX}" ROTPROOF_LAYER_ROOT ${root})
  set_property(GLOBAL APPEND PROPERTY ROTPROOF_LAYERS ${target})
endfunction()
