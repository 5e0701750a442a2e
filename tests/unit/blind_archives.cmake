# cmake -DNM=... -DWORLD=<gs_world's archive> -DARCHIVES=<a;b;...> -P blind_archives.cmake
# A scout is blind by construction: no archive it may be built from defines or
# calls anything of World's (World::reset draws the true world from a seed). The
# link closure is checked when CMake configures (core/CMakeLists.txt); this checks
# what was compiled. gs_world's own archive must define World::reset, or the check
# would pass for want of a name to find.
function(symbols archive out)
  execute_process(COMMAND ${NM} -C ${archive} OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm -C ${archive} failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

symbols(${WORLD} text)
if(NOT text MATCHES "T gs::World::reset\\(unsigned long\\)")
  message(FATAL_ERROR "${WORLD} does not define gs::World::reset(unsigned long): the check below would prove nothing")
endif()
foreach(archive ${ARCHIVES})
  symbols(${archive} text)
  string(REGEX MATCHALL "[^\n]*gs::World::[^\n]*" hits "${text}")
  if(hits)
    string(REPLACE ";" "\n  " hits "${hits}")
    message(FATAL_ERROR "${archive} refers to World (a scout could draw the true world):\n  ${hits}")
  endif()
  message(STATUS "${archive}: no gs::World symbol")
endforeach()
