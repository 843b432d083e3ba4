# capek_cs.ts and capek_en.ts are kept in the repository (refresh them with translations/update.sh);
# the build compiles them to .qm with lrelease and embeds them as :/i18n/*.qm.
set(_ts ${CMAKE_CURRENT_SOURCE_DIR}/capek_cs.ts ${CMAKE_CURRENT_SOURCE_DIR}/capek_en.ts)
set_source_files_properties(${_ts} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR})
qt5_add_translation(_qm ${_ts})
set(_qrc ${CMAKE_CURRENT_BINARY_DIR}/capek_translations.qrc)
file(WRITE ${_qrc} "<RCC><qresource prefix=\"/i18n\">\n<file>capek_cs.qm</file>\n<file>capek_en.qm</file>\n</qresource></RCC>\n")
# rcc by hand rather than qt5_add_resources: its dependency scan runs at configure time, before
# lrelease has made the .qm files, so a parallel build could run rcc first.
set(_qrc_cpp ${CMAKE_CURRENT_BINARY_DIR}/qrc_capek_translations.cpp)
add_custom_command(
  OUTPUT ${_qrc_cpp}
  COMMAND Qt5::rcc --name capek_translations --output ${_qrc_cpp} ${_qrc}
  DEPENDS ${_qrc} ${_qm}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Embedding the translations")
add_library(capek_translations OBJECT ${_qrc_cpp} ${_qm})
target_link_libraries(capek_translations PRIVATE Qt5::Core)
