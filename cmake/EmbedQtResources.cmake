# capek_embed_qt_resources(TARGET NAME PREFIX FILES...) makes an OBJECT library TARGET holding the
# built files FILES (paths relative to the current binary folder, made by custom commands) as Qt
# resources under PREFIX (":PREFIX/file"). Linked into a program, its objects register the resource
# themselves, without Q_INIT_RESOURCE.
# rcc runs by hand rather than through qt5_add_resources, which scans the qrc at configure time,
# before the files it lists have been built. The qrc is written with file(CONFIGURE), which touches
# it only when its text changes: a re-configure (every commit, since the version follows git's
# HEAD) then rebuilds and relinks nothing.
function(capek_embed_qt_resources target name prefix)
  set(_files)
  set(_depends)
  foreach(f ${ARGN})
    string(APPEND _files "<file>${f}</file>\n")
    list(APPEND _depends ${CMAKE_CURRENT_BINARY_DIR}/${f})
  endforeach()
  set(_qrc ${CMAKE_CURRENT_BINARY_DIR}/${name}.qrc)
  file(CONFIGURE OUTPUT ${_qrc} CONTENT "<RCC><qresource prefix=\"${prefix}\">\n${_files}</qresource></RCC>\n")
  set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/qrc_${name}.cpp)
  add_custom_command(
    OUTPUT ${_cpp}
    COMMAND Qt5::rcc --name ${name} --output ${_cpp} ${_qrc}
    DEPENDS ${_qrc} ${_depends}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Embedding ${name}")
  add_library(${target} OBJECT ${_cpp} ${_depends})
  target_link_libraries(${target} PRIVATE Qt5::Core)
endfunction()
