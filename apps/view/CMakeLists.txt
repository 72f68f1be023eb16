# auvview: the interactive page view.html of a run or campaign folder (docs/figures.md).
# A Python script (Debian's /usr/bin/python3, standard library only) that inlines Debian's
# three.js and dygraphs (cmake/deps.sh plots) with its own style and scripts. auvsim and
# auvcampaign run the copy beside them (AUVLOS_VIEW_FILES, apps/CMakeLists.txt); this folder
# makes the command: build/.../apps/view/auvview in the build tree, <prefix>/bin/auvview
# installed (its files then in <prefix>/share/auvlos/).
if(NOT TARGET auvsim)
  return()
endif()
set(outputs ${CMAKE_CURRENT_BINARY_DIR}/auvview)
set(copies "")
foreach(file IN LISTS AUVLOS_VIEW_FILES)
  get_filename_component(name ${file} NAME)
  list(APPEND outputs ${CMAKE_CURRENT_BINARY_DIR}/${name})
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${CMAKE_CURRENT_BINARY_DIR}/${name})
endforeach()
add_custom_command(OUTPUT ${outputs}
                   ${copies}
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/auvview.py
                           ${CMAKE_CURRENT_BINARY_DIR}/auvview
                   DEPENDS ${AUVLOS_VIEW_FILES} VERBATIM)
add_custom_target(auvview_files ALL DEPENDS ${outputs})
install(PROGRAMS auvview.py DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME auvview COMPONENT auvlos_tools)
