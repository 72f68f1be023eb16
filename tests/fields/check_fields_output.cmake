# cmake -DEXE=auvfields -DWORK=dir -P check_fields_output.cmake (see CMakeLists.txt beside it)
set(files grid_attractive.csv grid_repulsive.csv grid_local_minimum.csv streamline_local_minimum.csv
          grid_landmark_field.csv grid_line_field.csv streamlines_line_field.csv fields.json)

# expect_failure(<what> <dir>): auvfields DIR exits 3 with one line on stderr naming DIR.
function(expect_failure what dir)
  execute_process(COMMAND ${EXE} ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCHALL "\n" breaks "${err}")
  list(LENGTH breaks lines)
  string(FIND "${err}" "${dir}" named)
  if(NOT rc EQUAL 3 OR NOT lines EQUAL 1 OR named EQUAL -1)
    message(FATAL_ERROR "${what}: expected exit 3 and one line naming ${dir}, got '${rc}':\n${err}")
  endif()
endfunction()

function(no_temporaries dir)
  file(GLOB left "${dir}/*.tmp.*")
  if(left)
    message(FATAL_ERROR "temporaries left behind: ${left}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# A complete run, into a folder whose parents do not exist yet.
execute_process(COMMAND ${EXE} ${WORK}/a/b RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "auvfields into a fresh folder: exit '${rc}': ${err}")
endif()
foreach(f IN LISTS files)
  file(SIZE ${WORK}/a/b/${f} size)
  if(size EQUAL 0)
    message(FATAL_ERROR "auvfields wrote an empty ${f}")
  endif()
endforeach()
no_temporaries(${WORK}/a/b)

# A run that cannot write its first file (a folder stands where grid_attractive.csv goes):
# exit 3, and fields.json and the other grids of the earlier run are kept byte for byte.
file(READ ${WORK}/a/b/fields.json earlier_json)
file(READ ${WORK}/a/b/grid_repulsive.csv earlier_grid)
file(REMOVE ${WORK}/a/b/grid_attractive.csv)
file(MAKE_DIRECTORY ${WORK}/a/b/grid_attractive.csv)
expect_failure("grid_attractive.csv is a folder" ${WORK}/a/b)
file(READ ${WORK}/a/b/fields.json now_json)
file(READ ${WORK}/a/b/grid_repulsive.csv now_grid)
if(NOT now_json STREQUAL earlier_json OR NOT now_grid STREQUAL earlier_grid)
  message(FATAL_ERROR "a failed auvfields run changed the earlier run's files")
endif()
no_temporaries(${WORK}/a/b)

# A file of the folder that is a symbolic link to a file elsewhere: the run replaces the link
# with its own file and never writes through it (the file it pointed to is kept).
file(REMOVE_RECURSE ${WORK}/a/b/grid_attractive.csv)
file(WRITE ${WORK}/precious.txt "written by someone else\n")
file(REMOVE ${WORK}/a/b/grid_repulsive.csv)
file(CREATE_LINK ${WORK}/precious.txt ${WORK}/a/b/grid_repulsive.csv SYMBOLIC)
execute_process(COMMAND ${EXE} ${WORK}/a/b RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ ${WORK}/precious.txt precious)
if(NOT rc EQUAL 0 OR NOT precious STREQUAL "written by someone else\n" OR IS_SYMLINK ${WORK}/a/b/grid_repulsive.csv)
  message(FATAL_ERROR "auvfields wrote through a symbolic link in its folder (exit '${rc}': ${err})")
endif()

# A folder another process holds locked (flock(1) runs auvfields while holding it, no
# shell): refused with exit 3.
find_program(FLOCK flock)
if(FLOCK)
  execute_process(COMMAND ${FLOCK} ${WORK}/a/b ${EXE} ${WORK}/a/b RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 3 OR NOT err MATCHES "in use by another run")
    message(FATAL_ERROR "auvfields into a locked folder: exit '${rc}' (expected 3): ${err}")
  endif()
endif()

# An output folder that is a file, or lies under one.
file(WRITE ${WORK}/plain "not a folder\n")
expect_failure("OUT_DIR is a file" ${WORK}/plain)
expect_failure("OUT_DIR under a file" ${WORK}/plain/sub)
file(READ ${WORK}/plain kept)
if(NOT kept STREQUAL "not a folder\n")
  message(FATAL_ERROR "auvfields changed the file given as its output folder")
endif()
message(STATUS "auvfields outputs: ok")
