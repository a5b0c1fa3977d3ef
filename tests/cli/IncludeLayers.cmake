# Checks that no #include "..." runs from a lower layer of clMPS to a higher
# one, and that nothing under libmps/ names opencl/. The layers, lowest
# first (README, "Layout"); a file may include its own layer and those below:
#   formulas (and libmps/Vector3.hpp)  the maths shared with the OpenCL programs
#   dictionary, case, particles, io    reading cases, particle state, files
#   mps                                the models, the Backend, the cpu reference
#   run                                the time loop and the function objects
#   opencl, solvers                    the OpenCL backend, mpsSolver
#   cmake -DROOT=<source tree> -P IncludeLayers.cmake
set(layers formulas dictionary case particles io mps run opencl solvers)

function(layer_of path out)  # path relative to ROOT
  if(path MATCHES "^libmps/([^/]+)/")
    set(name ${CMAKE_MATCH_1})
  elseif(path MATCHES "^libmps/")
    set(name formulas)
  elseif(path MATCHES "^(opencl|solvers)/")
    set(name ${CMAKE_MATCH_1})
  else()
    set(name "")
  endif()
  list(FIND layers "${name}" index)
  set(${out} ${index} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/libmps/* ${ROOT}/opencl/* ${ROOT}/solvers/*)
set(violations "")
foreach(source IN LISTS sources)
  if(NOT source MATCHES "\\.(h|hpp|cpp|cl)$")
    continue()
  endif()
  layer_of(${source} own)
  get_filename_component(dir ${source} DIRECTORY)
  file(STRINGS ${ROOT}/${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE ".*include[ \t]*\"([^\"]+)\".*" "\\1" included "${line}")
    set(found "")
    foreach(candidate ${dir}/${included} libmps/${included} opencl/${included})
      if(EXISTS ${ROOT}/${candidate})
        set(found ${candidate})
        break()
      endif()
    endforeach()
    if(found STREQUAL "")
      continue()  # generated, or a system header in quotes
    endif()
    layer_of(${found} theirs)
    if(theirs GREATER own)
      string(APPEND violations "  ${source} includes ${found}: a higher layer\n")
    endif()
  endforeach()
  if(source MATCHES "^libmps/")
    file(STRINGS ${ROOT}/${source} named REGEX "opencl/")
    if(named)
      string(APPEND violations "  ${source} names opencl/: ${named}\n")
    endif()
  endif()
endforeach()
if(violations)
  message(FATAL_ERROR "includes against the layers (${layers}):\n${violations}")
endif()
list(LENGTH sources count)
message(STATUS "${count} files, no include against the layers")
