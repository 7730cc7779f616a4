# The repository stands on its own: no file in it may cite a document that lives outside it (the
# design notes beside the checkout). Equations and conventions are in docs/conventions.md; cite
# its sections instead ("docs/conventions.md §Tilt angles").
# Usage: cmake -DROOT=<source dir> -P check_self_contained.cmake
# The patterns are written with bracket classes so that this file does not match itself.
set(pattern "method[.]md|[.][.]/shared|shared/(design|seed)/")
if(NOT ROOT)
  message(FATAL_ERROR "pass -DROOT=<source dir>")
endif()

find_program(GIT git)
set(hits "")
if(GIT AND EXISTS "${ROOT}/.git")
  # Tracked files (as they are in the working tree), text only (-I).
  execute_process(COMMAND ${GIT} -C ${ROOT} grep -n -I -E "${pattern}"
                  OUTPUT_VARIABLE hits RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc GREATER 1)
    message(FATAL_ERROR "git grep failed (${rc}): ${err}")
  endif()
  set(how "tracked files")
else()
  # Not a git checkout (a source archive): every file but build trees.
  file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE ${ROOT} ${ROOT}/*)
  foreach(f IN LISTS files)
    if(f MATCHES "^(build[^/]*|\\.git|\\.cache|runs)/")
      continue()
    endif()
    file(STRINGS ${ROOT}/${f} lines REGEX "${pattern}")
    foreach(l IN LISTS lines)
      string(APPEND hits "${f}: ${l}\n")
    endforeach()
  endforeach()
  set(how "files")
endif()

if(NOT hits STREQUAL "")
  message(FATAL_ERROR "these lines cite a document outside the repository; point them to "
                      "docs/conventions.md (or another page in docs/) instead:\n${hits}")
endif()
message(STATUS "no ${how} under ${ROOT} cite a document outside the repository")
